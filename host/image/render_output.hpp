// Writes a RenderResult to disk with OpenImageIO. The pixels are already in
// their final format (the device converted them), so this only copies bytes:
// PNG gets the 8-bit RGB the output kernel packed, EXR the float RGB. The file
// is encoded in memory and written by write_file_atomically: a failed render
// or write leaves any old file as it was and no partial or temporary file.
#pragma once

#include "clraster/clraster.hpp"

#include <filesystem>
#include <string>

namespace clr {

enum class ImageKind { png8, exr_float };

// The kind for an output path by extension; throws for an unsupported one.
ImageKind image_kind_for(const std::filesystem::path& path);

void write_render_result(const std::filesystem::path& path, const RenderResult& image);

// The encoded bytes of `image` in the format of `name`'s extension (what
// write_render_result writes; `clraster render -o - --format png` sends them
// to stdout under the name "<stdout>.png"); `name` is also the one in errors.
std::string encode_render_result(const RenderResult& image, const std::filesystem::path& name);

} // namespace clr
