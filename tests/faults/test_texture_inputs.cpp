// Texture files as odd inputs (docs/scene-format-extensions.md, "Textures"):
// a FIFO, a device, a directory, a symlink loop, an unreadable, empty,
// truncated or huge image named by map_kd: `clraster plan` exits 1 at once
// with one line naming the scene, the key and the texture, and never reads a
// pixel of an over-sized image.
#include "fault_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

namespace clr::faults {
namespace {

using ::testing::HasSubstr;

// A one-plane scene whose material names `texture` as map_kd.
fs::path textured_scene(const fs::path& dir, const std::string& texture) {
  const fs::path path = dir / "textured.json";
  write_bytes(path, R"({
  "format": "clraster-scene/1",
  "image": { "width": 40, "height": 30 },
  "camera": { "eye": [0, 2, 4], "target": [0, 0, 0] },
  "materials": { "m": { "map_kd": ")" +
                        texture + R"(" } },
  "lights": [ { "type": "directional", "direction": [-1, -2, -1] } ],
  "objects": [ { "primitive": "plane", "size": [4, 4], "material": "m" } ]
})");
  return path;
}

RunOptions timeout(int seconds) {
  RunOptions o;
  o.timeout_s = seconds;
  return o;
}

void expect_one_line_error(const fs::path& dir, const std::string& texture, const std::string& reason) {
  const Outcome o = clraster({"plan", textured_scene(dir, texture).string()}, timeout(10));
  EXPECT_EQ(o.exit_code, 1) << o.all();
  EXPECT_EQ(line_count(o.err), 1) << o.all();
  EXPECT_THAT(o.err, HasSubstr("textured.json: materials.m.map_kd: texture '" + (dir / texture).string() + "': "))
      << o.all();
  EXPECT_THAT(o.err, HasSubstr(reason)) << o.all();
}

TEST(TextureInputs, SpecialFilesAreRefusedAtOnce) {
  const fs::path dir = scratch();
  ASSERT_EQ(::mkfifo((dir / "pipe.png").c_str(), 0644), 0);
  fs::create_symlink("/dev/zero", dir / "zero.png");
  fs::create_directory(dir / "dir.png");
  fs::create_symlink("b.png", dir / "a.png");
  fs::create_symlink("a.png", dir / "b.png");
  expect_one_line_error(dir, "pipe.png", "not a regular file");
  expect_one_line_error(dir, "zero.png", "not a regular file");
  expect_one_line_error(dir, "dir.png", "not a regular file");
  expect_one_line_error(dir, "a.png", "no such file"); // the loop resolves to nothing
  expect_one_line_error(dir, "none.png", "no such file");
}

TEST(TextureInputs, BrokenAndHugeImagesNameTheReason) {
  const fs::path dir = scratch();
  write_noise_image(dir / "good.png", 16, 16, 1);
  const std::string good = read_bytes(dir / "good.png");
  write_bytes(dir / "empty.png", "");
  write_bytes(dir / "truncated.png", good.substr(0, good.size() / 2));
  write_bytes(dir / "text.png", "not an image at all\n");
  write_noise_image(dir / "wide.png", 8200, 1, 2);
  expect_one_line_error(dir, "empty.png", "the file is empty");
  expect_one_line_error(dir, "truncated.png", "cannot read its pixels");
  expect_one_line_error(dir, "text.png", "not an image OpenImageIO can read");
  expect_one_line_error(dir, "wide.png", "8200 x 1 is over the limit of 8192 texels per side");
  const Outcome ok = clraster({"plan", textured_scene(dir, "good.png").string()}, timeout(30));
  EXPECT_EQ(ok.exit_code, 0) << ok.all();
  EXPECT_THAT(ok.out, HasSubstr("-DCLR_HAS_TEXTURES")) << ok.all();
  EXPECT_THAT(ok.out, HasSubstr("tex_texels")) << ok.all();
}

} // namespace
} // namespace clr::faults
