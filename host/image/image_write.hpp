// Image files in and out through OpenImageIO: clr::FloatImage <-> PNG, EXR and
// whatever else OpenImageIO reads. Errors are std::runtime_error with a
// one-line message naming the file.
#pragma once

#include "image/float_image.hpp"

#include <filesystem>

namespace clr {

// Writes `channels` (1..4) interleaved linear floats per pixel, row 0 at the top.
// The format follows the extension. Float formats (.exr, .hdr, .tif/.tiff,
// .pfm) keep the values as 32-bit float. Every other format (.png, ...) stores
// 8 bits per channel: round(255 * clamp(c, 0, 1)), no gamma curve unless
// `srgb` is set, in which case colour channels (not alpha) pass through the
// sRGB transfer function first; `srgb` is ignored for float formats.
// The file is written under a temporary name next to `path` and renamed at the
// end, so a failure never leaves a partial file behind.
void write_image(const std::filesystem::path& path, int width, int height, int channels, const float* pixels,
                 bool srgb = false);
void write_image(const std::filesystem::path& path, const FloatImage& image, bool srgb = false);

// Reads the first subimage of any format OpenImageIO knows, every channel, as
// float (8-bit values v become v / 255, no gamma is undone).
FloatImage read_image(const std::filesystem::path& path);

// True for extensions written as float by write_image.
bool is_float_format(const std::filesystem::path& path);

// The 8-bit code write_image stores for linear value `c`.
unsigned char quantize_unorm8(float c, bool srgb = false);

} // namespace clr
