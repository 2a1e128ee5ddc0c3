// Image files in and out through OpenImageIO: clr::FloatImage <-> PNG, EXR and
// whatever else OpenImageIO reads. Errors are std::runtime_error with a
// one-line message naming the file (FileWriteError for writes).
#pragma once

#include "image/float_image.hpp"

#include <filesystem>
#include <string>

namespace clr {

// Writes `channels` (1..4) interleaved linear floats per pixel, row 0 at the top.
// The format follows the extension. Float formats (.exr, .hdr, .tif/.tiff)
// keep the values as 32-bit float. Every other format (.png, ...) stores
// 8 bits per channel: round(255 * clamp(c, 0, 1)), no gamma curve unless
// `srgb` is set, in which case colour channels (not alpha) pass through the
// sRGB transfer function first; `srgb` is ignored for float formats.
// The image is encoded in memory and written with write_file_atomically
// (image/atomic_file.hpp): a failure leaves any old file as it was and no
// partial or temporary file behind.
void write_image(const std::filesystem::path& path, int width, int height, int channels, const float* pixels,
                 bool srgb = false);
void write_image(const std::filesystem::path& path, const FloatImage& image, bool srgb = false);

enum class PixelType { uint8, float32 };

// The bytes of an image file in the format `path`'s extension names, encoded
// in memory from `channels` interleaved values per pixel of `type`. Formats
// whose OpenImageIO writer cannot encode in memory are refused.
std::string encode_image(const std::filesystem::path& path, int width, int height, int channels, PixelType type,
                         const void* pixels);

// Throws (as a write would) unless `path`'s extension names a format that
// encode_image can write: checked before long work whose result goes there.
void check_image_format(const std::filesystem::path& path);

// Reads the first subimage of any format OpenImageIO knows, every channel, as
// float (8-bit values v become v / 255, no gamma is undone).
FloatImage read_image(const std::filesystem::path& path);

// True for extensions written as float by write_image.
bool is_float_format(const std::filesystem::path& path);

// The 8-bit code write_image stores for linear value `c`.
unsigned char quantize_unorm8(float c, bool srgb = false);

} // namespace clr
