// Consumes a RenderResult and an output path; produces the image file,
// encoded in memory and written by write_file_atomically.
#include "image/render_output.hpp"

#include "image/atomic_file.hpp"
#include "image/image_write.hpp"
#include "image/message_text.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace clr {
namespace {} // namespace

ImageKind image_kind_for(const std::filesystem::path& path) {
  std::string ext = lower_extension(path);
  if (ext == ".png")
    return ImageKind::png8;
  if (ext == ".exr")
    return ImageKind::exr_float;
  throw std::runtime_error(path_for_message(path.string()) + ": unsupported output format '" +
                           shorten_for_message(ext) + "' (use .png or .exr)");
}

std::string encode_render_result(const RenderResult& image, const std::filesystem::path& name) {
  const ImageKind kind = image_kind_for(name);
  const std::size_t values = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3;
  if (kind == ImageKind::png8 ? image.rgb8.size() != values : image.rgb.size() != values)
    throw FileWriteError(name, "the render result holds no image of its size in this format");
  return kind == ImageKind::png8
             ? encode_image(name, image.width, image.height, 3, PixelType::uint8, image.rgb8.data())
             : encode_image(name, image.width, image.height, 3, PixelType::float32, image.rgb.data());
}

void write_render_result(const std::filesystem::path& path, const RenderResult& image) {
  write_file_atomically(path, encode_render_result(image, path));
}

} // namespace clr
