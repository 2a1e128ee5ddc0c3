// The lecture gallery end to end: scripts/gallery.sh --small renders every
// scene of scenes/lecture/ and assembles the labelled contact sheet (checked
// for its layout, one render per scene and a non-blank tile and label each);
// a broken scene fails the script by name; and, in float (EXR), the five
// "terms" scenes are free of NaN/Inf and the four single-term images add up
// to the full model.
#include "clraster/clraster.hpp"
#include "image/image_write.hpp"
#include "support/reference_compare.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace clr::test {
namespace {

namespace fs = std::filesystem;

// The --small layout documented in scripts/gallery.sh.
constexpr int kColumns = 4, kTileW = 160, kTileH = 100, kLabelH = 16, kPad = 2;

struct Pixels {
  int w = 0, h = 0, channels = 0;
  std::vector<float> v;
  float at(int x, int y, int c) const { return v[(std::size_t(y) * w + x) * channels + c]; }
};

Pixels read_pixels(const fs::path& path) {
  try {
    FloatImage image = read_image(path);
    return Pixels{image.width, image.height, image.channels, std::move(image.pixels)};
  } catch (const std::runtime_error&) {
    return Pixels{}; // the caller's size check fails and names the file
  }
}

std::string quoted(const fs::path& p) {
  std::string q = "'"; // appended, not "'" + ...: GCC 12 warns (-Wrestrict) on that once inlined here
  q += p.string();
  q += "'";
  return q;
}

// Runs a shell command, returns its exit status (-1 if it did not exit normally).
int run(const std::string& command) {
  int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<fs::path> lecture_scenes() {
  std::vector<fs::path> scenes;
  for (const auto& e : fs::directory_iterator(source_dir() / "scenes" / "lecture"))
    if (e.is_regular_file() && e.path().extension() == ".json")
      scenes.push_back(e.path());
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

TEST(Gallery, SmallGalleryRendersEverySceneIntoTheContactSheet) {
  const std::vector<fs::path> scenes = lecture_scenes();
  ASSERT_GE(scenes.size(), 30u) << "scenes/lecture/ lost figures";
  const fs::path out = scratch_dir("gallery");
  const fs::path log = out / "gallery.log";
  const std::string command = "bash " + quoted(source_dir() / "scripts" / "gallery.sh") + " " +
                              quoted(clraster_binary()) + " " + quoted(out / "sheet") + " --small > " + quoted(log) +
                              " 2>&1";
  ASSERT_EQ(run(command), 0) << command << "\n" << read_text(log);

  // One render per scene, at a quarter of the scene's size (rounded up).
  for (const fs::path& scene : scenes) {
    SCOPED_TRACE(scene.filename().string());
    const Scene s = load_scene_file(scene);
    const Pixels img = read_pixels(out / "sheet" / "renders" / (scene.stem().string() + ".png"));
    ASSERT_GT(img.w, 0) << "no render";
    EXPECT_EQ(img.w, (s.image.width + 3) / 4);
    EXPECT_EQ(img.h, (s.image.height + 3) / 4);
    EXPECT_TRUE(fs::exists(out / "sheet" / "tiles" / (scene.stem().string() + ".png")));
  }
  std::size_t renders = 0;
  for (const auto& e : fs::directory_iterator(out / "sheet" / "renders"))
    renders += e.path().extension() == ".png";
  EXPECT_EQ(renders, scenes.size()) << "renders/ holds other files than one per scene";

  const Pixels sheet = read_pixels(out / "sheet" / "contact-sheet.png");
  ASSERT_GT(sheet.w, 0) << "no readable contact sheet";
  const int n = int(scenes.size()), rows = (n + kColumns - 1) / kColumns;
  EXPECT_EQ(sheet.w, kColumns * kTileW + (kColumns - 1) * kPad);
  ASSERT_EQ(sheet.h, rows * (kTileH + kLabelH) + (rows - 1) * kPad);
  ASSERT_EQ(sheet.channels, 3);
  for (float v : sheet.v)
    ASSERT_TRUE(std::isfinite(v));
  // Every tile shows a picture (not one flat colour) and a label (light text).
  for (int i = 0; i < n; ++i) {
    SCOPED_TRACE(scenes[std::size_t(i)].filename().string());
    const int x0 = (i % kColumns) * (kTileW + kPad), y0 = (i / kColumns) * (kTileH + kLabelH + kPad);
    float lo = 1, hi = 0, label = 0;
    for (int y = y0; y < y0 + kTileH; ++y)
      for (int x = x0; x < x0 + kTileW; ++x)
        for (int c = 0; c < 3; ++c) {
          lo = std::min(lo, sheet.at(x, y, c));
          hi = std::max(hi, sheet.at(x, y, c));
        }
    for (int y = y0 + kTileH; y < y0 + kTileH + kLabelH; ++y)
      for (int x = x0; x < x0 + kTileW; ++x)
        label = std::max(label, sheet.at(x, y, 0));
    EXPECT_GT(hi - lo, 0.1f) << "tile " << i << " is blank";
    EXPECT_GT(label, 0.5f) << "tile " << i << " has no label text";
  }
}

TEST(Gallery, BrokenSceneFailsTheScriptByName) {
  const fs::path out = scratch_dir("gallery_broken");
  fs::create_directories(out / "scenes");
  std::ofstream(out / "scenes" / "01-broken.json")
      << R"({"format": "clraster-scene/1", "image": {"width": 64, "height": 40},
             "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
             "objects": [{"primitive": "sphere", "material": "missing"}]})";
  const fs::path log = out / "gallery.log";
  const std::string command = "bash " + quoted(source_dir() / "scripts" / "gallery.sh") + " " +
                              quoted(clraster_binary()) + " " + quoted(out / "sheet") + " --small --scenes " +
                              quoted(out / "scenes") + " > " + quoted(log) + " 2>&1";
  EXPECT_NE(run(command), 0);
  const std::string text = read_text(log);
  EXPECT_NE(text.find("scene 01-broken"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out / "sheet" / "contact-sheet.png"));
}

// The terms figures in linear float: no NaN or Inf anywhere, and (with a black
// background, which the sum would otherwise count four times)
// ambient + diffuse + specular + emissive == all summed.
TEST(Gallery, TermScenesAreFiniteAndAddUpToTheFullModel) {
  const fs::path out = scratch_dir("gallery_terms");
  const char* names[] = {"01-terms-ambient", "02-terms-diffuse", "03-terms-specular", "04-terms-emissive",
                         "05-terms-sum"};
  std::vector<Pixels> img;
  for (const char* name : names) {
    const fs::path exr = out / (std::string(name) + ".exr");
    const std::string command = quoted(clraster_binary()) + " render " +
                                quoted(source_dir() / "scenes" / "lecture" / (std::string(name) + ".json")) + " -o " +
                                quoted(exr) + " --width 160 --height 100 --set image.background=0 > " +
                                quoted(out / "render.log") + " 2>&1";
    ASSERT_EQ(run(command), 0) << command << "\n" << read_text(out / "render.log");
    img.push_back(read_pixels(exr));
    ASSERT_EQ(img.back().w, 160) << name;
    ASSERT_EQ(img.back().h, 100) << name;
    ASSERT_GE(img.back().channels, 3) << name;
    for (float v : img.back().v)
      ASSERT_TRUE(std::isfinite(v)) << name << " holds NaN or Inf";
  }
  double max_err = 0, total = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 160; ++x)
      for (int c = 0; c < 3; ++c) {
        double sum = 0;
        for (int t = 0; t < 4; ++t)
          sum += img[std::size_t(t)].at(x, y, c);
        const double full = img[4].at(x, y, c);
        max_err = std::max(max_err, std::abs(sum - full) / std::max(1.0, full));
        total += full;
      }
  EXPECT_LT(max_err, 1e-4);
  EXPECT_GT(total / (160.0 * 100 * 3), 0.05) << "the full-model image is nearly black";
}

// The texture-filter figures (31-34) at 160 x 100, rendered in process, in
// the band of floor 12 to 60 units away (rows 49 to 58), where a pixel's
// footprint spans one to several checks: trilinear blurs it (its variation
// is a fraction of anisotropic's), and anisotropic is closest to the texture
// integrated over each pixel (the reference with 256 lookups per pixel),
// nearer than the aliased nearest and bilinear.
TEST(Gallery, TextureFilterFiguresBlurAliasAndStaySharp) {
  const fs::path dir = source_dir() / "scenes" / "lecture";
  const char* names[] = {"31-texture-nearest", "32-texture-bilinear", "33-texture-trilinear", "34-texture-anisotropic"};
  const std::vector<std::string> size{"image.width=160", "image.height=100"};
  const int w = 160, y0 = 49, y1 = 59;
  ref::ReferenceOptions footprint;
  footprint.samples = 1;
  footprint.texture_samples = 256;
  const ref::FloatImage want =
      ref::render_reference(load_scene_file(dir / (std::string(names[3]) + ".json"), size), footprint);
  ASSERT_EQ(want.width, w);
  double spread[4] = {}, error[4] = {};
  for (int i = 0; i < 4; ++i) {
    const Image img = render(load_scene_file(dir / (std::string(names[i]) + ".json"), size));
    ASSERT_EQ(img.w, w) << names[i];
    for (int y = y0; y < y1; ++y) {
      double mean = 0;
      for (int x = 0; x < w; ++x)
        mean += img.at(x, y).g / w;
      for (int x = 0; x < w; ++x) {
        spread[i] += std::abs(img.at(x, y).g - mean);
        const double d = img.at(x, y).g - want.pixels[want.index(x, y, 1)];
        error[i] += d * d;
      }
    }
    const int n = w * (y1 - y0);
    spread[i] /= n;
    error[i] = std::sqrt(error[i] / n);
    std::printf("%s: mean deviation %.4f, RMSE against the integrated texture %.4f\n", names[i], spread[i], error[i]);
  }
  // Measured: deviation 0.360, 0.346, 0.053, 0.131; RMSE 0.293, 0.280, 0.110, 0.026.
  EXPECT_LT(spread[2], 0.5 * spread[3]) << "trilinear does not blur the far floor";
  EXPECT_LT(error[3], 0.5 * error[0]) << "anisotropic is not closer than nearest";
  EXPECT_LT(error[3], 0.5 * error[1]) << "anisotropic is not closer than bilinear";
  EXPECT_LT(error[3], error[2]) << "anisotropic is not closer than trilinear";
}

// examples/textured-spot: the glTF the example writes from spot.obj renders
// with its base colour map: the cow shows the dark checks and the light
// checks' tints (red growing with u, blue falling with it), which an
// untextured (or unsampled) base colour would not.
TEST(Gallery, TexturedGltfExampleShowsItsTexture) {
  if (!have_model("spot.obj"))
    GTEST_SKIP() << "needs ../shared/models/spot.obj";
  const fs::path out = scratch_dir("gallery_textured_spot");
  const fs::path log = out / "render.log";
  const std::string command = "CLRASTER=" + quoted(clraster_binary()) + " bash " +
                              quoted(source_dir() / "examples" / "textured-spot" / "render.sh") + " " + quoted(out) +
                              " --width 160 --height 100 > " + quoted(log) + " 2>&1";
  ASSERT_EQ(run(command), 0) << command << "\n" << read_text(log);
  const Pixels img = read_pixels(out / "textured-spot.png");
  ASSERT_EQ(img.w, 160);
  ASSERT_EQ(img.h, 100);
  int reddish = 0, bluish = 0;
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x) {
      const float r = img.at(x, y, 0), b = img.at(x, y, 2);
      reddish += r > 0.1f && r > 1.5f * b;
      bluish += b > 0.1f && b > 1.5f * r;
    }
  std::printf("textured spot: %d reddish, %d bluish pixels\n", reddish, bluish);
  EXPECT_GT(reddish, 100);
  EXPECT_GT(bluish, 100);
}

} // namespace
} // namespace clr::test
