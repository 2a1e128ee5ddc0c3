// The device form of a scene's textures (kernels/clr_shared.h, "textures"):
// per material its maps (clr_MaterialMaps), per texture its level range, per
// level its place in one texel array of 4x4-texel tiles (CLR_TEX_TILE, so a
// block of neighbouring samples reads few cache lines). Built once
// per scene on the host from the pyramids loading made; the plan sizes the
// texel buffer with texture_texel_count, the same layout.
#pragma once

#include "clr_shared.h"
#include "scene/scene.hpp"

#include <cstdint>
#include <vector>

namespace clr {

struct TextureArrays {
  std::vector<clr_MaterialMaps> mat_maps; // one per Scene::materials entry
  std::vector<clr_Texture> textures;      // each distinct image once
  std::vector<clr_TexLevel> levels;
  bool float_texels = false;         // the texel format (texture_texels_are_float)
  std::vector<std::uint32_t> texels; // texture_texel_words per texel, levels padded to whole tiles
};

// True when a texel of a texture the scene uses lies outside [0, 1] (an HDR
// image): then every texel is 4 floats (the plan's CLR_TEX_FLOAT), else RGBA
// 16-bit unorm, 2 words (a quarter of the shuffles and half the bytes per lookup).
bool texture_texels_are_float(const Scene& scene);

// 32-bit words per texel of each format.
inline std::uint32_t texture_texel_words(bool float_texels) {
  return float_texels ? 4 : 2;
}

// True when a material some object uses has a texture map (the plan's CLR_HAS_TEXTURES).
bool scene_has_textures(const Scene& scene);
// The filters and wrap modes the drawn textured materials use, bit (1 << CLR_FILTER_*)
// and (1 << CLR_WRAP_*): the shading kernel compiles only their code (CLR_TEX_FILTERS, CLR_TEX_WRAPS).
std::uint32_t texture_filter_mask(const Scene& scene);
std::uint32_t texture_wrap_mask(const Scene& scene);

// The distinct images the materials objects use name, in first-use order.
std::vector<const TextureImage*> scene_textures(const Scene& scene);

// Texels the layout takes for the scene's textures, padding included.
std::uint64_t texture_texel_count(const Scene& scene);

// Throws std::runtime_error when the texel array would pass the 32-bit texel
// offsets of clr_TexLevel.
TextureArrays build_texture_arrays(const Scene& scene);

// The filter, wrap and probe count a material's maps use (its own, else the scene's).
clr_MaterialMaps device_material_maps(const MaterialMaps& maps, const Render& render,
                                      const std::vector<const TextureImage*>& textures);

// Index of texel (x, y) of a level in the tiled layout, from the level's first texel.
inline std::uint64_t tiled_texel_index(std::uint32_t x, std::uint32_t y, std::uint32_t tiles_x) {
  const std::uint32_t mask = CLR_TEX_TILE - 1;
  const std::uint64_t tile = std::uint64_t(y >> CLR_TEX_TILE_LOG2) * tiles_x + (x >> CLR_TEX_TILE_LOG2);
  return tile * CLR_BLOCK + ((y & mask) << CLR_TEX_TILE_LOG2) + (x & mask);
}

} // namespace clr
