// Image-difference metrics between two renders (typically the reference and
// the rasterizer): RMSE, PSNR, max abs error, the share of pixels over a
// threshold, mean SSIM, optional FLIP, and a false-colour error image.
// Definitions (all over linear float values, no gamma):
// - per-value error d = |a - b| over every pixel and channel; a NaN or inf
//   that differs counts as an infinite error;
// - RMSE = sqrt(mean(d^2)); PSNR = 10 log10(1 / mean(d^2)) dB (peak 1.0),
//   +inf for identical images; max abs = max(d);
// - share over threshold: pixels whose max-channel error > threshold, over all
//   pixels. Default threshold 1.5/255: two 8-bit encodings one code apart
//   (error 1/255) are not counted, two or more codes apart are;
// - SSIM (Wang, Bovik, Sheikh, Simoncelli 2004): on luminance
//   Y = 0.2126 R + 0.7152 G + 0.0722 B clamped to [0, 1], an 11x11 Gaussian
//   window (sigma 1.5, normalised), C1 = (0.01 L)^2, C2 = (0.03 L)^2 with
//   L = 1, averaged over every window position fully inside the image; an
//   image under 11 pixels in width or height uses one window over the whole
//   image with uniform weights;
// - NaN and Inf: counted per image over every value; a pair with any is a
//   failed comparison (the command exits 3);
// - FLIP: NVIDIA's FLIP through Python and the PyPI package
//   `flip-evaluator` (LDR-FLIP, or HDR-FLIP when both files are .exr); a
//   missing package is an error naming what to install, never a silently
//   shorter report.
#pragma once

#include "image/float_image.hpp"

#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>

namespace clr {

struct CompareOptions {
  double threshold = 1.5 / 255.0;
  bool ssim = true;
};

struct CompareResult {
  int width = 0, height = 0, channels = 0;
  double rmse = 0.0;
  double psnr = std::numeric_limits<double>::infinity();
  double max_abs = 0.0;
  double threshold = 0.0;
  std::size_t pixels_over = 0;
  double share_over = 0.0; // pixels_over / (width * height)
  double ssim = 1.0;
  std::optional<double> flip;
  std::size_t nan_a = 0, inf_a = 0, nan_b = 0, inf_b = 0; // non-finite values in each image
  bool has_non_finite() const { return nan_a + inf_a + nan_b + inf_b > 0; }
};

// a and b must have the same width, height and channel count; otherwise
// std::invalid_argument with a one-line message ("image sizes differ: ...").
CompareResult compare_images(const FloatImage& a, const FloatImage& b, const CompareOptions& options = {});

// Mean SSIM on luminance as defined above (channels 0..2 of RGB/RGBA, or the
// single channel of a grey image).
double ssim_luminance(const FloatImage& a, const FloatImage& b);

// 1..4 channels to RGB: grey replicated, alpha dropped.
FloatImage to_rgb(const FloatImage& image);

// RGB false-colour map of the per-pixel max-channel error: 0 maps to the
// bottom of viridis, `max_error` (or more) to its top.
FloatImage error_image(const FloatImage& a, const FloatImage& b, double max_error);

// Reads both files (any format read_image knows) as RGB; throws
// std::runtime_error naming the files when they differ in size.
struct RgbPair {
  FloatImage a, b;
};
RgbPair read_rgb_pair(const std::filesystem::path& a, const std::filesystem::path& b);

// Reads both files with read_rgb_pair, compares them and,
// when `with_flip`, adds FLIP (an error when it is not available). Throws std::runtime_error naming
// the files for unreadable or differently sized images.
CompareResult compare_image_files(const std::filesystem::path& a, const std::filesystem::path& b,
                                  const CompareOptions& options = {}, bool with_flip = false);

// Mean FLIP error of `test` against `reference` (image files). Python is
// CLRASTER_PYTHON, else /opt/clraster/venv/bin/python3 (made by
// scripts/install-deps.sh), else python3 on PATH. Throws std::runtime_error
// "FLIP not available: ... (install it: ...)" when Python or flip-evaluator
// is missing, "FLIP failed: ..." when the evaluation fails.
double flip_mean_error(const std::filesystem::path& reference, const std::filesystem::path& test);

} // namespace clr
