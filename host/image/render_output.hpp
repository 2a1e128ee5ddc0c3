// Writes a RenderResult to disk with OpenImageIO. The pixels are already in
// their final format (the device converted them), so this only copies bytes:
// PNG gets the 8-bit RGB the output kernel packed, EXR the float RGB. The file
// is encoded in memory and written by write_file_atomically: a failed render
// or write leaves any old file as it was and no partial or temporary file.
#pragma once

#include "clraster/clraster.hpp"

#include <filesystem>

namespace clr {

enum class ImageKind { png8, exr_float };

// The kind for an output path by extension; throws for an unsupported one.
ImageKind image_kind_for(const std::filesystem::path& path);

void write_render_result(const std::filesystem::path& path, const RenderResult& image);

} // namespace clr
