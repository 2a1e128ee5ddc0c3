// The image-file plugin (host/image/image_plugin.hpp) missing or not a
// plugin: a render, a texture and `clraster compare` each fail with one line
// naming the plugin file, exit 1, and leave no output file; the same
// commands work with the plugin the build put beside the library.
#include "fault_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace clr::faults {
namespace {

using ::testing::HasSubstr;

RunOptions with_plugin(const std::string& path) {
  return {.env = {{"CLRASTER_IMAGE_PLUGIN", path}}, .timeout_s = 60};
}

void expect_plugin_error(const Outcome& o, const std::string& plugin, const std::string& reason) {
  EXPECT_EQ(o.exit_code, 1) << o.all();
  EXPECT_EQ(line_count(o.err), 1) << o.all();
  EXPECT_THAT(o.err, HasSubstr("cannot load the image plugin " + plugin + " (" + reason)) << o.all();
}

TEST(ImagePlugin, MissingOrNotAPluginFailsInOneLineAndWritesNothing) {
  const fs::path dir = scratch();
  const fs::path scene = write_small_scene(dir);
  const fs::path not_a_plugin = dir / "not-a-plugin.so";
  write_bytes(not_a_plugin, "text, not an ELF object");
  const std::pair<fs::path, std::string> cases[] = {{dir / "missing.so", "no such file"},
                                                    {not_a_plugin, not_a_plugin.string() + ": file too short"}};
  for (const auto& [plugin, reason] : cases) {
    SCOPED_TRACE(plugin.string());
    const fs::path out = dir / "out.png";
    expect_plugin_error(clraster({"render", scene.string(), "-o", out.string()}, with_plugin(plugin.string())),
                        plugin.string(), reason);
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(entries(dir), (std::vector<std::string>{"not-a-plugin.so", "scene.json"}));
  }
}

TEST(ImagePlugin, ATextureWithoutThePluginNamesSceneKeyAndPlugin) {
  const fs::path dir = scratch();
  write_noise_image(dir / "kd.png", 4, 4, 1);
  write_bytes(dir / "textured.json", R"({
  "format": "clraster-scene/1",
  "image": { "width": 40, "height": 30 },
  "camera": { "eye": [0, 2, 4], "target": [0, 0, 0] },
  "materials": { "m": { "map_kd": "kd.png" } },
  "lights": [ { "type": "directional", "direction": [-1, -2, -1] } ],
  "objects": [ { "primitive": "plane", "size": [4, 4], "material": "m" } ]
})");
  const std::string plugin = (dir / "missing.so").string();
  const Outcome o = clraster({"plan", (dir / "textured.json").string()}, with_plugin(plugin));
  expect_plugin_error(o, plugin, "no such file");
  EXPECT_THAT(o.err, HasSubstr("textured.json: materials.m.map_kd: texture '")) << o.all();
  // The plugin the build installed beside the library reads it.
  const Outcome good = clraster({"plan", (dir / "textured.json").string()});
  EXPECT_EQ(good.exit_code, 0) << good.all();
}

TEST(ImagePlugin, CompareWithoutThePluginFailsInOneLine) {
  const fs::path dir = scratch();
  write_noise_image(dir / "a.png", 8, 8, 1);
  write_noise_image(dir / "b.png", 8, 8, 2);
  const std::string plugin = (dir / "missing.so").string();
  const Outcome o = clraster({"compare", (dir / "a.png").string(), (dir / "b.png").string(), "--no-flip", "--diff",
                              (dir / "diff.png").string()},
                             with_plugin(plugin));
  expect_plugin_error(o, plugin, "no such file");
  EXPECT_FALSE(fs::exists(dir / "diff.png"));
}

} // namespace
} // namespace clr::faults
