// Texture files for material maps (docs/scene-format-extensions.md,
// "Textures"): read with OpenImageIO, decoded to linear RGBA float, with the
// mip pyramid built here at load time, so the renderer only uploads it.
#pragma once

#include "scene/scene.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace clr {

// What a map is used for: colour maps (kd, ks, ke) are sRGB-decoded when the
// file is 8-bit; map_d is linear and takes the image's alpha (or its first
// channel when it has no alpha) into the texels' fourth channel.
enum class TextureRole { colour, coverage };

// The largest side a texture may have, and the most texels of level 0: a
// larger file is refused before its pixels are read (the pyramid of the
// largest is 8192^2 x 16 bytes x 4/3 = 1.4 GB in host memory).
inline constexpr int kMaxTextureSide = 8192;

// The most mip levels a texture can have (log2(kMaxTextureSide) + 1).
inline constexpr int kMaxTextureLevels = 14;

// Loads `file` for the material key `where` of `scene_file`; every fault
// (missing, unreadable, corrupt, zero-size, over the cap) is a SceneError
// naming the scene file, the key and the texture file.
std::shared_ptr<const TextureImage> load_texture(const std::filesystem::path& file, TextureRole role,
                                                 const std::string& scene_file, const std::string& where);

// A texture path as a model or MTL file writes it: Windows separators ('\\')
// read as '/' (exporters on Windows write ".\\wood.jpg").
std::filesystem::path texture_path(std::string_view written);

// The pyramid of a level-0 image (exposed for the tests): each level the 2x2
// box average of the one before in linear space; where a side is odd, the
// last texel of the smaller level also averages the last row or column.
std::vector<TextureImage::Level> build_mip_pyramid(TextureImage::Level base);

// The sRGB transfer function's inverse (IEC 61966-2-1), in double.
double srgb_to_linear(double encoded);

} // namespace clr
