// Consumes float pixel arrays (or files) and produces image files (or
// FloatImages) via OpenImageIO. Writes go to "<name>.tmp-<pid>" next to the
// target and are renamed into place only once complete.
#include "image/image_write.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace clr {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

double srgb_encode(double c) {
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& reason) {
  throw std::runtime_error("cannot write " + path.string() + ": " + reason);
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

// Writes the whole image to `temp`, with the format chosen from `target`'s extension.
void write_to(const std::filesystem::path& target, const std::filesystem::path& temp, const OIIO::ImageSpec& spec,
              const void* data) {
  auto out = OIIO::ImageOutput::create(target.string());
  if (!out)
    fail(target, "no image format for extension '" + target.extension().string() + "'");
  if (!out->open(temp.string(), spec))
    fail(target, out->geterror());
  const bool ok = out->write_image(spec.format, data);
  const std::string error = ok ? std::string() : out->geterror();
  if (!out->close() || !ok)
    fail(target, error.empty() ? out->geterror() : error);
}

} // namespace

bool is_float_format(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".exr" || ext == ".hdr" || ext == ".tif" || ext == ".tiff" || ext == ".pfm";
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
  const bool as_float = is_float_format(path);
  OIIO::ImageSpec spec(width, height, channels, as_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  std::vector<unsigned char> bytes;
  if (!as_float)
    bytes = to_unorm8(pixels, count, channels, srgb);

  const std::filesystem::path temp = path.string() + ".tmp-" + std::to_string(::getpid());
  try {
    write_to(path, temp, spec, as_float ? static_cast<const void*>(pixels) : bytes.data());
    std::filesystem::rename(temp, path);
  } catch (const std::filesystem::filesystem_error& e) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    fail(path, e.code().message());
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw;
  }
}

void write_image(const std::filesystem::path& path, const FloatImage& image, bool srgb) {
  if (image.pixels.size() != image.pixel_count() * static_cast<std::size_t>(image.channels))
    fail(path, "pixel buffer does not match the image size");
  write_image(path, image.width, image.height, image.channels, image.pixels.data(), srgb);
}

FloatImage read_image(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) {
    const std::string error = OIIO::geterror();
    throw std::runtime_error("cannot read " + path.string() + ": " + (error.empty() ? "unknown error" : error));
  }
  const OIIO::ImageSpec& spec = in->spec();
  FloatImage image{spec.width, spec.height, spec.nchannels, {}};
  image.pixels.resize(image.pixel_count() * static_cast<std::size_t>(image.channels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
    throw std::runtime_error("cannot read " + path.string() + ": " + in->geterror());
  in->close();
  return image;
}

} // namespace clr
