// Rasterizer images against the exact reference renderer, on the pixels
// where both must agree to float precision: away from silhouettes (the 3x3
// neighbourhood sees a single object in the reference's triangle-id AOV).
#pragma once

#include "clraster/clraster.hpp"
#include "reference/reference_renderer.hpp"

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace clr::test {

struct Image {
  int w = 0, h = 0;
  std::vector<float> rgb;
  glm::vec3 at(int x, int y) const {
    const float* p = &rgb[3 * (std::size_t(y) * w + x)];
    return {p[0], p[1], p[2]};
  }
};

// Renders `s` with the rasterizer (float output), optionally an AOV.
Image render(const Scene& s, const std::string& aov = "");

// Object index of each pixel centre (-1: background) from the reference's triangle-id AOV.
std::vector<int> reference_objects(const Scene& s);

// Largest per-channel |raster - reference| over interior pixels; fails the
// test when fewer than a quarter of the pixels are interior.
float max_interior_error(const Scene& s, const Image& img, ref::ReferenceOptions options);

// 1 where the pixel and its 8 neighbours see the same object at their centres
// in the reference (one border pixel is never interior); the mask of
// max_interior_error. With `every_layer`, the same must hold for each object
// rendered alone, so silhouettes behind transparent surfaces count too.
std::vector<std::uint8_t> interior_pixels(const Scene& s, bool every_layer = false);

// 1 where light `light` (an index into s.lights) is partly visible in the
// 16-sample reference (0 < vis < 1) anywhere in the pixel's 3x3 neighbourhood,
// or where the neighbourhood holds both lit and shadowed pixels: the shadow
// boundary, where a sample lying on it may go either way.
std::vector<std::uint8_t> shadow_boundary(const Scene& s, std::size_t light);

// Errors of `got` against `want` over the pixels where mask is 1 (all pixels
// when the mask is empty): largest per-channel |difference|, PSNR (peak 1, on
// linear colour, over those pixels), and how many pixels were compared.
struct MaskedError {
  float max_abs = 0;
  double psnr = 0;
  int pixels = 0;
  int over = 0; // pixels with a channel differing by more than `threshold`
};
MaskedError masked_error(const Image& got, const ref::FloatImage& want, const std::vector<std::uint8_t>& mask,
                         float threshold = 1.5f / 255.0f);

} // namespace clr::test
