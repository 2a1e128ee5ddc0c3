#include "scene/texture_load.hpp"

#include "image/image_plugin.hpp"

#include "scene/scene_error.hpp"
#include "scene/scene_text.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <system_error>
#include <unistd.h>

namespace clr {
namespace {

// One level from the one before: texel (x, y) averages source texels
// [2x, 2x + 1] (and 2x + 2 for the last texel of an odd side).
TextureImage::Level half_level(const TextureImage::Level& src) {
  TextureImage::Level dst;
  dst.width = std::max(1, src.width / 2);
  dst.height = std::max(1, src.height / 2);
  dst.texels.resize(std::size_t(dst.width) * std::size_t(dst.height));
  auto span = [](int d, int dst_side, int src_side) {
    int lo = std::min(2 * d, src_side - 1), hi = std::min(2 * d + 1, src_side - 1);
    if (d == dst_side - 1)
      hi = src_side - 1; // an odd side's last row or column joins the last texel
    return std::pair{lo, hi};
  };
  for (int y = 0; y < dst.height; ++y) {
    auto [y0, y1] = span(y, dst.height, src.height);
    for (int x = 0; x < dst.width; ++x) {
      auto [x0, x1] = span(x, dst.width, src.width);
      glm::dvec4 sum(0.0);
      for (int sy = y0; sy <= y1; ++sy)
        for (int sx = x0; sx <= x1; ++sx)
          sum += glm::dvec4(src.texels[std::size_t(sy) * std::size_t(src.width) + std::size_t(sx)]);
      dst.texels[std::size_t(y) * std::size_t(dst.width) + std::size_t(x)] =
          glm::vec4(sum / double((y1 - y0 + 1) * (x1 - x0 + 1)));
    }
  }
  return dst;
}

// libpng prints its errors (a truncated file: "libpng error: IDAT: Read
// error") on stderr itself, beside the one line OpenImageIO returns: while a
// texture's pixels are read, fd 2 points at /dev/null. Loading runs on one
// thread before any render starts.
class QuietStderr {
public:
  QuietStderr() : saved_(::dup(2)) {
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0)
      ::dup2(null, 2);
    if (null >= 0)
      ::close(null);
  }
  ~QuietStderr() {
    if (saved_ >= 0) {
      ::dup2(saved_, 2);
      ::close(saved_);
    }
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

private:
  int saved_;
};

// OpenImageIO's messages may span lines; ours are one.
std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

// RGBA from a file's channels: grey (1), grey + alpha (2), RGB (3), RGBA (4+).
glm::vec4 rgba_of(const float* p, int channels) {
  if (channels == 1)
    return {p[0], p[0], p[0], 1.0f};
  if (channels == 2)
    return {p[0], p[0], p[0], p[1]};
  return {p[0], p[1], p[2], channels >= 4 ? p[3] : 1.0f};
}

} // namespace

std::filesystem::path texture_path(std::string_view written) {
  std::string p(written);
  std::replace(p.begin(), p.end(), '\\', '/');
  return p;
}

double srgb_to_linear(double e) {
  return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

std::vector<TextureImage::Level> build_mip_pyramid(TextureImage::Level base) {
  std::vector<TextureImage::Level> levels;
  levels.push_back(std::move(base));
  while (levels.back().width > 1 || levels.back().height > 1)
    levels.push_back(half_level(levels.back()));
  return levels;
}

std::shared_ptr<const TextureImage> load_texture(const std::filesystem::path& file, TextureRole role,
                                                 const std::string& scene_file, const std::string& where) {
  auto fail = [&](const std::string& reason) -> void {
    throw SceneError(scene_file, where, "texture " + quote(file.string()) + ": " + reason);
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    fail(std::filesystem::exists(file, ec) ? "not a regular file" : "no such file");
  if (::access(file.c_str(), R_OK) != 0)
    fail(std::strerror(errno));
  if (std::filesystem::file_size(file, ec) == 0)
    fail("the file is empty");
  const image_plugin::ImageCodec* codec = nullptr;
  try {
    codec = &image_plugin::image_codec();
  } catch (const std::runtime_error& e) {
    fail(e.what()); // named by the scene file and key like any texture fault
  }
  std::string error;
  std::unique_ptr<image_plugin::ImageReader> in = codec->open(file.string(), error);
  if (!in)
    fail("not an image OpenImageIO can read (" + one_line(error) + ")");
  const image_plugin::ImageHeader spec = in->header();
  if (spec.width <= 0 || spec.height <= 0 || spec.channels <= 0)
    fail("the image has no pixels");
  if (spec.width > kMaxTextureSide || spec.height > kMaxTextureSide || spec.depth > 1)
    fail(std::to_string(spec.width) + " x " + std::to_string(spec.height) + " is over the limit of " +
         std::to_string(kMaxTextureSide) + " texels per side");
  const int channels = spec.channels;
  std::vector<float> pixels(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(channels));
  bool read = false;
  {
    QuietStderr quiet;
    read = in->read_pixels(pixels.data());
  }
  if (!read)
    fail("cannot read its pixels (" + one_line(in->error()) + ")");
  const bool srgb = role == TextureRole::colour && spec.eight_bit;
  TextureImage::Level base{spec.width, spec.height, {}};
  base.texels.resize(std::size_t(spec.width) * std::size_t(spec.height));
  for (std::size_t i = 0; i < base.texels.size(); ++i) {
    glm::vec4 t = rgba_of(pixels.data() + i * std::size_t(channels), channels);
    for (int c = 0; c < 4; ++c)
      if (!std::isfinite(t[c]))
        fail("texel " + std::to_string(i) + " is not finite");
    if (srgb)
      for (int c = 0; c < 3; ++c)
        t[c] = float(srgb_to_linear(t[c]));
    if (role == TextureRole::coverage && channels != 2 && channels < 4)
      t.w = t.x; // no alpha channel: the first channel is the coverage
    base.texels[i] = t;
  }
  auto image = std::make_shared<TextureImage>();
  image->source = file.string();
  image->levels = build_mip_pyramid(std::move(base));
  return image;
}

} // namespace clr
