// The shared image writer/reader: the 8-bit PNG rule round(255 * clamp(c)),
// optional sRGB encoding, float EXR round trips, and no partial file on failure.
#include "image/image_write.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace clr {
namespace {

TEST(ImageWrite, PngStoresRoundedClampedLinearValues) {
  EXPECT_EQ(quantize_unorm8(-0.5f), 0);
  EXPECT_EQ(quantize_unorm8(2.0f), 255);
  EXPECT_EQ(quantize_unorm8(0.5f), 128); // 127.5 rounds half away from zero
  EXPECT_EQ(quantize_unorm8(100.0f / 255.0f), 100);
  EXPECT_EQ(quantize_unorm8(std::nanf("")), 0);
  EXPECT_EQ(quantize_unorm8(0.5f, true), 188); // sRGB(0.5) = 0.7354
  const auto dir = test::scratch_dir("image_write");
  const float px[6] = {0.0f, 0.2f, 1.5f, 0.5f, -1.0f, 100.0f / 255.0f};
  write_image(dir / "t.png", 2, 1, 3, px);
  const FloatImage back = read_image(dir / "t.png");
  ASSERT_EQ(back.width, 2);
  ASSERT_EQ(back.channels, 3);
  const int expect[6] = {0, 51, 255, 128, 0, 100};
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(std::lround(back.pixels[i] * 255.0f), expect[i]) << i;
}

TEST(ImageWrite, ExrKeepsFloats) {
  const auto dir = test::scratch_dir("image_write_exr");
  FloatImage img = make_float_image(3, 2, 4, 0.0f);
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] = 0.1234567f * static_cast<float>(i) - 0.3f;
  write_image(dir / "t.exr", img);
  const FloatImage back = read_image(dir / "t.exr");
  ASSERT_EQ(back.channels, 4);
  ASSERT_EQ(back.pixels.size(), img.pixels.size());
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    EXPECT_EQ(back.pixels[i], img.pixels[i]);
}

TEST(ImageWrite, FailureLeavesNoFile) {
  const auto dir = test::scratch_dir("image_write_fail");
  const float px[3] = {1, 1, 1};
  EXPECT_THROW(write_image(dir / "t.unknownext", 1, 1, 3, px), std::runtime_error);
  EXPECT_THROW(write_image(dir / "no-such-dir" / "t.png", 1, 1, 3, px), std::runtime_error);
  EXPECT_THROW(write_image(dir / "t.png", 0, 1, 3, px), std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  EXPECT_THROW(read_image(dir / "missing.png"), std::runtime_error);
}

} // namespace
} // namespace clr
