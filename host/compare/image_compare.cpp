// Consumes two FloatImages (or image files); produces the error metrics of
// image_compare.hpp and a viridis false-colour error image.
#include "compare/image_compare.hpp"

#include "image/image_write.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace clr {
namespace {

std::string size_text(const FloatImage& img) {
  return std::to_string(img.width) + "x" + std::to_string(img.height) + "x" + std::to_string(img.channels);
}

double value_error(float a, float b) {
  if (a == b)
    return 0.0;
  const double d = std::abs(static_cast<double>(a) - static_cast<double>(b));
  return std::isfinite(d) ? d : std::numeric_limits<double>::infinity();
}

// Matplotlib's viridis at t = 0, 0.1, ..., 1 (display sRGB values).
constexpr std::array<std::array<float, 3>, 11> kViridis{{
    {0.267004f, 0.004874f, 0.329415f},
    {0.282623f, 0.140926f, 0.457517f},
    {0.253935f, 0.265254f, 0.529983f},
    {0.206756f, 0.371758f, 0.553117f},
    {0.163625f, 0.471133f, 0.558148f},
    {0.127568f, 0.566949f, 0.550556f},
    {0.134692f, 0.658636f, 0.517649f},
    {0.266941f, 0.748751f, 0.440573f},
    {0.477504f, 0.821444f, 0.318195f},
    {0.741388f, 0.873449f, 0.149561f},
    {0.993248f, 0.906157f, 0.143936f},
}};

std::array<float, 3> viridis(double t) {
  t = std::isnan(t) ? 1.0 : std::clamp(t, 0.0, 1.0);
  const double x = t * 10.0;
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(x), 9);
  const float f = static_cast<float>(x - static_cast<double>(i));
  std::array<float, 3> c;
  for (int k = 0; k < 3; ++k)
    c[k] = kViridis[i][k] + f * (kViridis[i + 1][k] - kViridis[i][k]);
  return c;
}

} // namespace

FloatImage to_rgb(const FloatImage& image) {
  if (image.channels == 3)
    return image;
  FloatImage out = make_float_image(image.width, image.height, 3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int k = 0; k < 3; ++k)
        out.at(x, y, k) = image.at(x, y, image.channels >= 3 ? k : 0);
  return out;
}

CompareResult compare_images(const FloatImage& a, const FloatImage& b, const CompareOptions& options) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels)
    throw std::invalid_argument("image sizes differ: " + size_text(a) + " vs " + size_text(b));
  CompareResult r;
  r.width = a.width;
  r.height = a.height;
  r.channels = a.channels;
  r.threshold = options.threshold;
  double sum_sq = 0.0;
  for (std::size_t p = 0; p < a.pixel_count(); ++p) {
    double pixel_max = 0.0;
    for (int k = 0; k < a.channels; ++k) {
      const std::size_t i = p * static_cast<std::size_t>(a.channels) + static_cast<std::size_t>(k);
      r.nan_a += std::isnan(a.pixels[i]);
      r.inf_a += std::isinf(a.pixels[i]);
      r.nan_b += std::isnan(b.pixels[i]);
      r.inf_b += std::isinf(b.pixels[i]);
      const double d = value_error(a.pixels[i], b.pixels[i]);
      sum_sq += d * d;
      pixel_max = std::max(pixel_max, d);
    }
    r.max_abs = std::max(r.max_abs, pixel_max);
    r.pixels_over += pixel_max > options.threshold;
  }
  const double values = static_cast<double>(a.pixel_count()) * a.channels;
  const double mse = values > 0 ? sum_sq / values : 0.0;
  r.rmse = std::sqrt(mse);
  r.psnr = mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
  r.share_over = a.pixel_count() > 0 ? static_cast<double>(r.pixels_over) / static_cast<double>(a.pixel_count()) : 0.0;
  if (options.ssim)
    r.ssim = ssim_luminance(a, b);
  return r;
}

FloatImage error_image(const FloatImage& a, const FloatImage& b, double max_error) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels)
    throw std::invalid_argument("image sizes differ: " + size_text(a) + " vs " + size_text(b));
  FloatImage out = make_float_image(a.width, a.height, 3);
  const double scale = max_error > 0.0 ? 1.0 / max_error : 0.0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      double e = 0.0;
      for (int k = 0; k < a.channels; ++k)
        e = std::max(e, value_error(a.at(x, y, k), b.at(x, y, k)));
      const std::array<float, 3> c = viridis(scale > 0.0 ? e * scale : (e > 0.0 ? 1.0 : 0.0));
      for (int k = 0; k < 3; ++k)
        out.at(x, y, k) = c[k];
    }
  return out;
}

RgbPair read_rgb_pair(const std::filesystem::path& a, const std::filesystem::path& b) {
  RgbPair pair{to_rgb(read_image(a)), to_rgb(read_image(b))};
  if (pair.a.width != pair.b.width || pair.a.height != pair.b.height)
    throw std::runtime_error(a.string() + " is " + std::to_string(pair.a.width) + "x" + std::to_string(pair.a.height) +
                             " but " + b.string() + " is " + std::to_string(pair.b.width) + "x" +
                             std::to_string(pair.b.height) + ": images must be the same size");
  return pair;
}

CompareResult compare_image_files(const std::filesystem::path& a, const std::filesystem::path& b,
                                  const CompareOptions& options, bool with_flip) {
  const RgbPair pair = read_rgb_pair(a, b);
  CompareResult r = compare_images(pair.a, pair.b, options);
  if (with_flip)
    r.flip = flip_mean_error(a, b);
  return r;
}

} // namespace clr
