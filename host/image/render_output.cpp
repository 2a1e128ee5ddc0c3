#include "image/render_output.hpp"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <unistd.h>

namespace clr {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void write_pixels(const std::filesystem::path& tmp, const std::string& format_name, int w, int h, int channels,
                  OIIO::TypeDesc type, const void* pixels) {
  auto out = OIIO::ImageOutput::create(format_name);
  if (!out)
    throw std::runtime_error("cannot create a " + format_name + " writer: " + OIIO::geterror());
  OIIO::ImageSpec spec(w, h, channels, type);
  if (!out->open(tmp.string(), spec) || !out->write_image(type, pixels) || !out->close())
    throw std::runtime_error(out->geterror());
}

} // namespace

ImageKind image_kind_for(const std::filesystem::path& path) {
  std::string ext = lower_extension(path);
  if (ext == ".png")
    return ImageKind::png8;
  if (ext == ".exr")
    return ImageKind::exr_float;
  throw std::runtime_error(path.string() + ": unsupported output format '" + ext + "' (use .png or .exr)");
}

void write_render_result(const std::filesystem::path& path, const RenderResult& image) {
  ImageKind kind = image_kind_for(path);
  std::filesystem::path tmp = path;
  tmp += ".tmp" + std::to_string(::getpid()) + path.extension().string();
  try {
    if (kind == ImageKind::png8)
      write_pixels(tmp, "png", image.width, image.height, 3, OIIO::TypeDesc::UINT8, image.rgb8.data());
    else
      write_pixels(tmp, "openexr", image.width, image.height, 3, OIIO::TypeDesc::FLOAT, image.rgb.data());
    std::filesystem::rename(tmp, path);
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path.string() + ": cannot write image: " + e.what());
  }
}

} // namespace clr
