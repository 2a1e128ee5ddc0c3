// Consumes float pixel arrays (or files) and produces image files (or
// FloatImages) via the OpenImageIO plugin (image/image_plugin.hpp). Images
// are encoded in memory (OpenImageIO's IOProxy) and written with
// write_file_atomically: OpenImageIO's own file writers do not report every
// failed write (a PNG on a full disk "succeeded" as a truncated file), so no
// OpenImageIO writer ever touches a file.
#include "image/image_write.hpp"

#include "image/atomic_file.hpp"
#include "image/message_text.hpp"

#include "image/image_plugin.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace clr {
namespace {

double srgb_encode(double c) {
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& reason) {
  throw FileWriteError(path, reason);
}

[[noreturn]] void fail_read(const std::filesystem::path& path, const std::string& reason) {
  throw std::runtime_error("cannot read " + path_for_message(path.string()) + ": " +
                           shorten_for_message(reason.empty() ? "unknown error" : reason));
}

std::vector<unsigned char> to_unorm8(const float* pixels, std::size_t count, int channels, bool srgb) {
  std::vector<unsigned char> bytes(count);
  for (std::size_t i = 0; i < count; ++i) {
    // Alpha (the 4th channel, or the 2nd of grey+alpha) is never gamma-encoded.
    const int c = static_cast<int>(i % static_cast<std::size_t>(channels));
    const bool is_alpha = (channels == 4 && c == 3) || (channels == 2 && c == 1);
    bytes[i] = quantize_unorm8(pixels[i], srgb && !is_alpha);
  }
  return bytes;
}

} // namespace

void check_image_format(const std::filesystem::path& path) {
  if (const std::string why = image_plugin::image_codec().check_encodable(path.string()); !why.empty())
    fail(path, shorten_for_message(why, kMaxMessageChars));
}

std::string encode_image(const std::filesystem::path& path, int width, int height, int channels, PixelType type,
                         const void* pixels) {
  std::string bytes, error;
  if (!image_plugin::image_codec().encode(path.string(), width, height, channels, type == PixelType::float32, pixels,
                                          bytes, error))
    fail(path, shorten_for_message(error, kMaxMessageChars));
  return bytes;
}

bool is_float_format(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".exr" || ext == ".hdr" || ext == ".tif" || ext == ".tiff";
}

unsigned char quantize_unorm8(float c, bool srgb) {
  double v = std::isnan(c) ? 0.0 : std::clamp(static_cast<double>(c), 0.0, 1.0);
  if (srgb)
    v = srgb_encode(v);
  return static_cast<unsigned char>(std::lround(255.0 * v));
}

void write_image(const std::filesystem::path& path, int width, int height, int channels, const float* pixels,
                 bool srgb) {
  if (width <= 0 || height <= 0 || channels < 1 || channels > 4 || !pixels)
    fail(path, "invalid image (" + std::to_string(width) + "x" + std::to_string(height) + ", " +
                   std::to_string(channels) + " channels)");
  const std::size_t count =
      static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * static_cast<std::size_t>(channels);
  if (is_float_format(path)) {
    write_file_atomically(path, encode_image(path, width, height, channels, PixelType::float32, pixels));
    return;
  }
  const std::vector<unsigned char> bytes = to_unorm8(pixels, count, channels, srgb);
  write_file_atomically(path, encode_image(path, width, height, channels, PixelType::uint8, bytes.data()));
}

void write_image(const std::filesystem::path& path, const FloatImage& image, bool srgb) {
  if (image.pixels.size() != image.pixel_count() * static_cast<std::size_t>(image.channels))
    fail(path, "pixel buffer does not match the image size");
  write_image(path, image.width, image.height, image.channels, image.pixels.data(), srgb);
}

FloatImage read_image(const std::filesystem::path& path) {
  if (const std::string kind = non_regular_kind(path); !kind.empty())
    fail_read(path, "it is " + kind + ", not an image file"); // a FIFO would block OpenImageIO forever
  if (::access(path.c_str(), R_OK) != 0)
    fail_read(path, std::strerror(errno));
  std::string error;
  std::unique_ptr<image_plugin::ImageReader> in = image_plugin::image_codec().open(path.string(), error);
  if (!in)
    fail_read(path, "not an image OpenImageIO can read (" + error + ")");
  const image_plugin::ImageHeader header = in->header();
  FloatImage image{header.width, header.height, header.channels, {}};
  image.pixels.resize(image.pixel_count() * static_cast<std::size_t>(image.channels));
  if (!in->read_pixels(image.pixels.data()))
    fail_read(path, in->error());
  return image;
}

} // namespace clr
