// Rasterizer images against the exact reference renderer, on the pixels
// where both must agree to float precision: away from silhouettes (the 3x3
// neighbourhood sees a single object in the reference's triangle-id AOV).
#pragma once

#include "clraster/clraster.hpp"
#include "reference/reference_renderer.hpp"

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

} // namespace clr::test
