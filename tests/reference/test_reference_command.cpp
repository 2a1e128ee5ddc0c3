// The reference CLI entry end to end: a scene file in, a PNG/EXR out with
// the documented 8-bit rule; errors give one line, exit 1 and no file.
#include "image/image_write.hpp"
#include "reference/reference_command.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace clr {
namespace {

// An emissive square filling the middle of a 32 x 32 view over a grey background.
constexpr const char* kScene = R"({
  "format": "clraster-scene/1",
  "image": { "width": 32, "height": 32, "background": 0.25 },
  "camera": { "eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45, "near": 0.1, "far": 100 },
  "materials": { "glow": { "kd": 0, "ka": 0, "ke": [1.0, 0.5, 0.2] } },
  "lights": [],
  "objects": [ { "primitive": "plane", "size": [2, 2], "material": "glow",
                 "transform": { "rotate": [1, 0, 0, 90] } } ],
  "render": { "transparency": { "method": "none" } }
})";

TEST(ReferenceCommand, WritesPngAndExr) {
  const auto dir = test::scratch_dir("reference_command");
  std::ofstream(dir / "scene.json") << kScene;
  std::ostringstream out, err;
  ASSERT_EQ(run_reference_command(dir / "scene.json", dir / "out.png", {}, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("out.png"), std::string::npos);
  const FloatImage png = read_image(dir / "out.png");
  ASSERT_EQ(png.width, 32);
  EXPECT_NEAR(png.at(0, 0, 0), 64.0f / 255.0f, 1e-6); // round(255 * 0.25) = 64
  EXPECT_NEAR(png.at(16, 16, 0), 1.0f, 1e-6);
  EXPECT_NEAR(png.at(16, 16, 1), 128.0f / 255.0f, 1e-6);

  ASSERT_EQ(run_reference_command(dir / "scene.json", dir / "out.exr", {}, out, err), 0);
  const FloatImage exr = read_image(dir / "out.exr");
  EXPECT_FLOAT_EQ(exr.at(16, 16, 2), 0.2f);
}

TEST(ReferenceCommand, ErrorsWriteNothing) {
  const auto dir = test::scratch_dir("reference_command_errors");
  std::ostringstream out, err;
  EXPECT_EQ(run_reference_command(dir / "missing.json", dir / "out.png", {}, out, err), 1);
  const std::string message = err.str();
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  EXPECT_EQ(message.rfind("clraster reference: ", 0), 0u) << message;
  std::ofstream(dir / "scene.json") << kScene;
  ReferenceCommandOptions bad;
  bad.render.samples = 3;
  EXPECT_EQ(run_reference_command(dir / "scene.json", dir / "out.png", bad, out, err), 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
}

} // namespace
} // namespace clr
