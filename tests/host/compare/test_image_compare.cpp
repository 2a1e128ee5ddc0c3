// Image-compare metrics on constructed images with known answers, the
// false-colour error image, file-level comparison and the compare command's
// output and errors.
#include "compare/compare_command.hpp"
#include "compare/image_compare.hpp"
#include "image/image_write.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace clr {
namespace {

FloatImage ramp(int w, int h, float scale = 1.0f) {
  FloatImage img = make_float_image(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < 3; ++k)
        img.at(x, y, k) = scale * static_cast<float>((x + 2 * y + k) % 17) / 16.0f;
  return img;
}

TEST(ImageCompare, IdenticalImagesHaveNoError) {
  const FloatImage a = ramp(40, 30);
  const CompareResult r = compare_images(a, a);
  EXPECT_EQ(r.rmse, 0.0);
  EXPECT_TRUE(std::isinf(r.psnr));
  EXPECT_EQ(r.max_abs, 0.0);
  EXPECT_EQ(r.pixels_over, 0u);
  EXPECT_EQ(r.share_over, 0.0);
  EXPECT_DOUBLE_EQ(r.ssim, 1.0);
}

TEST(ImageCompare, KnownDifferenceOnAQuarterOfThePixels) {
  FloatImage a = make_float_image(64, 32, 3, 0.5f);
  FloatImage b = a;
  for (int y = 0; y < 16; ++y) // the top-left quarter
    for (int x = 0; x < 32; ++x)
      for (int k = 0; k < 3; ++k)
        b.at(x, y, k) = 0.5f + 0.125f; // 0.125 is exact in float
  const CompareResult r = compare_images(a, b);
  // mean(d^2) = 0.25 * 0.125^2
  EXPECT_DOUBLE_EQ(r.rmse, 0.0625);
  EXPECT_NEAR(r.psnr, 10.0 * std::log10(1.0 / (0.25 * 0.015625)), 1e-12);
  EXPECT_DOUBLE_EQ(r.max_abs, 0.125);
  EXPECT_EQ(r.pixels_over, 64u * 32u / 4u);
  EXPECT_DOUBLE_EQ(r.share_over, 0.25);
  EXPECT_LT(r.ssim, 1.0);
}

TEST(ImageCompare, PlusOneTenthOnAQuarter) {
  FloatImage a = make_float_image(20, 20, 3, 0.25f);
  FloatImage b = a;
  for (int y = 10; y < 20; ++y)
    for (int x = 10; x < 20; ++x)
      for (int k = 0; k < 3; ++k)
        b.at(x, y, k) += 0.1f;
  const double d = double(0.25f + 0.1f) - 0.25; // the float step actually stored
  const CompareResult r = compare_images(a, b);
  EXPECT_NEAR(r.rmse, std::sqrt(0.25 * d * d), 1e-12);
  EXPECT_NEAR(r.psnr, 10.0 * std::log10(1.0 / (0.25 * d * d)), 1e-9);
  EXPECT_NEAR(r.max_abs, d, 1e-12);
  EXPECT_DOUBLE_EQ(r.share_over, 0.25);
}

TEST(ImageCompare, ThresholdIsStrictAndPerPixelMaxChannel) {
  FloatImage a = make_float_image(2, 1, 3, 0.0f);
  FloatImage b = a;
  b.at(0, 0, 2) = 0.5f;  // one channel far off: the pixel counts
  b.at(1, 0, 0) = 0.25f; // exactly at the threshold: not over
  CompareOptions opts;
  opts.threshold = 0.25;
  const CompareResult r = compare_images(a, b, opts);
  EXPECT_EQ(r.pixels_over, 1u);
  EXPECT_DOUBLE_EQ(r.share_over, 0.5);
}

TEST(ImageCompare, NanCountsAsInfiniteError) {
  FloatImage a = make_float_image(4, 4, 3, 0.5f);
  FloatImage b = a;
  b.at(1, 1, 0) = std::nanf("");
  const CompareResult r = compare_images(a, b);
  EXPECT_TRUE(std::isinf(r.max_abs));
  EXPECT_EQ(r.pixels_over, 1u);
}

TEST(ImageCompare, SizeMismatchIsAOneLineError) {
  try {
    compare_images(make_float_image(4, 4), make_float_image(4, 5));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "image sizes differ: 4x4x3 vs 4x5x3");
  }
}

TEST(ImageCompare, SsimDropsWithNoiseAndIsSymmetric) {
  const FloatImage a = ramp(48, 40);
  FloatImage b = a;
  for (std::size_t i = 0; i < b.pixels.size(); i += 7)
    b.pixels[i] = 1.0f - b.pixels[i];
  const double s = ssim_luminance(a, b);
  EXPECT_LT(s, 0.95);
  EXPECT_GT(s, -1.0);
  EXPECT_DOUBLE_EQ(s, ssim_luminance(b, a));
  EXPECT_DOUBLE_EQ(ssim_luminance(ramp(5, 5), ramp(5, 5)), 1.0); // small-image fallback
}

TEST(ImageCompare, SsimOfConstantShiftFollowsTheLuminanceTerm) {
  // Two flat images: sigma = 0, so SSIM = (2 mu_a mu_b + C1) / (mu_a^2 + mu_b^2 + C1).
  const FloatImage a = make_float_image(32, 32, 3, 0.4f), b = make_float_image(32, 32, 3, 0.6f);
  const double ma = 0.4f, mb = 0.6f, c1 = 1e-4;
  // Luminance weights sum to 1 (up to rounding).
  EXPECT_NEAR(ssim_luminance(a, b), (2 * ma * mb + c1) / (ma * ma + mb * mb + c1), 1e-6);
}

TEST(ImageCompare, ErrorImageUsesViridis) {
  FloatImage a = make_float_image(2, 1, 3, 0.0f);
  FloatImage b = a;
  b.at(1, 0, 1) = 0.5f;
  const FloatImage e = error_image(a, b, 0.25); // saturates at the top
  EXPECT_NEAR(e.at(0, 0, 0), 0.267004f, 1e-6);  // viridis(0)
  EXPECT_NEAR(e.at(1, 0, 0), 0.993248f, 1e-6);  // viridis(1)
  EXPECT_NEAR(e.at(1, 0, 2), 0.143936f, 1e-6);
}

TEST(ImageCompare, FilesAndCommand) {
  const auto dir = test::scratch_dir("image_compare");
  const FloatImage a = ramp(32, 24);
  FloatImage b = a;
  b.at(3, 4, 0) = 1.0f - b.at(3, 4, 0);
  write_image(dir / "a.png", a);
  write_image(dir / "b.png", b);
  write_image(dir / "small.png", ramp(8, 8));

  const CompareResult r = compare_image_files(dir / "a.png", dir / "a.png");
  EXPECT_EQ(r.max_abs, 0.0);

  std::ostringstream out, err;
  CompareCliOptions opts;
  opts.diff = dir / "diff.png";
  opts.flip = false;
  EXPECT_EQ(run_compare_command((dir / "a.png").string(), (dir / "b.png").string(), opts, out, err), 0);
  EXPECT_NE(out.str().find("RMSE: "), std::string::npos);
  EXPECT_NE(out.str().find("PSNR: "), std::string::npos);
  EXPECT_NE(out.str().find("over threshold: "), std::string::npos);
  EXPECT_NE(out.str().find("(1 of 768 pixels"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("SSIM: "), std::string::npos);
  EXPECT_TRUE(err.str().empty());
  const FloatImage diff = read_image(dir / "diff.png");
  EXPECT_EQ(diff.width, 32);

  std::ostringstream out2, err2;
  EXPECT_EQ(run_compare_command((dir / "a.png").string(), (dir / "small.png").string(), opts, out2, err2), 1);
  EXPECT_TRUE(out2.str().empty());
  const std::string message = err2.str();
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1);
  EXPECT_NE(message.find("same size"), std::string::npos) << message;

  std::ostringstream out3, err3;
  EXPECT_EQ(run_compare_command((dir / "missing.png").string(), (dir / "a.png").string(), opts, out3, err3), 1);
  EXPECT_NE(err3.str().find("missing.png"), std::string::npos);
}

// FLIP is a documented metric: scripts/install-deps.sh installs it, and this
// fails (does not skip) where it is missing.
TEST(ImageCompare, FlipIsInstalledAndZeroForIdenticalImages) {
  const auto dir = test::scratch_dir("image_compare_flip");
  write_image(dir / "a.png", ramp(32, 32));
  write_image(dir / "b.png", ramp(32, 32, 0.25f));
  EXPECT_NEAR(flip_mean_error(dir / "a.png", dir / "a.png"), 0.0, 1e-6);
  EXPECT_GT(flip_mean_error(dir / "a.png", dir / "b.png"), 0.0);
}

TEST(ImageCompare, MissingFlipIsAClearErrorNotAShorterReport) {
  const auto dir = test::scratch_dir("image_compare_no_flip");
  write_image(dir / "a.png", ramp(8, 8));
  std::ofstream(dir / "python-without-flip") << "#!/bin/sh\nexit 3\n"; // as the import failing
  std::filesystem::permissions(dir / "python-without-flip", std::filesystem::perms::owner_all);
  setenv("CLRASTER_PYTHON", (dir / "python-without-flip").c_str(), 1);
  std::ostringstream out, err;
  const int code = run_compare_command((dir / "a.png").string(), (dir / "a.png").string(), {}, out, err);
  unsetenv("CLRASTER_PYTHON");
  EXPECT_EQ(code, 1);
  EXPECT_NE(err.str().find("FLIP not available"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("flip-evaluator"), std::string::npos) << err.str();
}

TEST(ImageCompare, NanAndInfAreCountedAndFailTheComparison) {
  const auto dir = test::scratch_dir("image_compare_nan");
  FloatImage a = ramp(8, 8), b = ramp(8, 8);
  b.at(1, 1, 0) = std::nanf("");
  b.at(2, 2, 1) = std::numeric_limits<float>::infinity();
  write_image(dir / "a.exr", a);
  write_image(dir / "b.exr", b);
  CompareCliOptions opts;
  opts.flip = false;
  std::ostringstream out, err;
  EXPECT_EQ(run_compare_command((dir / "a.exr").string(), (dir / "b.exr").string(), opts, out, err), 3);
  EXPECT_NE(out.str().find("NaN: 0 in A, 1 in B"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("Inf: 0 in A, 1 in B"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("result: FAIL"), std::string::npos) << out.str();
}

TEST(ImageCompare, MaxOverIsAPassFailBound) {
  const auto dir = test::scratch_dir("image_compare_max_over");
  FloatImage a = ramp(10, 10), b = a;
  for (int x = 0; x < 10; ++x)
    b.at(x, 0, 0) += 0.5f; // 10 % of the pixels over the threshold
  write_image(dir / "a.exr", a);
  write_image(dir / "b.exr", b);
  CompareCliOptions opts;
  opts.flip = false;
  for (const auto& [bound, expected] : std::vector<std::pair<double, int>>{{0.2, 0}, {0.1, 0}, {0.05, 3}, {0.0, 3}}) {
    opts.max_over = bound;
    std::ostringstream out, err;
    EXPECT_EQ(run_compare_command((dir / "a.exr").string(), (dir / "b.exr").string(), opts, out, err), expected)
        << bound << out.str() << err.str();
  }
}

} // namespace
} // namespace clr
