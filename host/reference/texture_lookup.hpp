// Texture lookups in double precision for the reference renderer (ground
// truth: bilinear lookups of level 0, integrated over the pixel by the
// reference's many samples per pixel) and for the tests of the kernels'
// filters. Conventions as kernels/lib/texture_sample.clh: u right, v up,
// texel centres at (i + 0.5) / size.
#pragma once

#include "scene/scene.hpp"

#include <glm/glm.hpp>

namespace clr::ref {

// An integral texel coordinate into [0, n) by the wrap mode.
double wrap_texel(double i, double n, TextureWrap wrap);

// The 2 x 2 texels around (u, v) of a level, bilinearly weighted.
glm::dvec4 bilinear_lookup(const TextureImage::Level& level, glm::dvec2 uv, TextureWrap wrap);

// The multipliers a material's maps give at texture coordinates uv: rgb of
// map_kd, map_ks, map_ke and the coverage of map_d (1 where a map is absent).
struct MapValues {
  glm::dvec3 kd{1.0}, ks{1.0}, ke{1.0};
  double d = 1.0;
};
MapValues material_map_values(const MaterialMaps& maps, glm::dvec2 uv);

// The alpha test of a cut-out (alpha_mode mask; kernels/lib/alpha_mask.clh):
// true where alpha * map_d(uv) < alpha_cutoff (map_d bilinear from level 0).
// False for materials that are not masked.
bool cut_out(const Material& m, glm::dvec2 uv);

} // namespace clr::ref
