#include "support/reference_compare.hpp"

#include <gtest/gtest.h>

namespace clr::test {

Image render(const Scene& s, const std::string& aov) {
  RenderOptions o;
  o.aov = aov;
  Renderer r(o);
  RenderResult out = r.render(s);
  return {out.width, out.height, out.rgb};
}

std::vector<int> reference_objects(const Scene& s) {
  ref::ReferenceOptions ro;
  ro.aov = ref::Aov::triangle_id;
  ref::FloatImage ids = ref::render_reference(s, ro);
  std::vector<int> out(std::size_t(s.image.width) * s.image.height, -1);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const float* p = &ids.pixels[3 * i];
    long code = std::lround(p[0] * 255) + 256 * std::lround(p[1] * 255) + 65536 * std::lround(p[2] * 255);
    long tri = code - 1;
    for (std::size_t o = 0; code > 0 && o < s.objects.size(); ++o) {
      long n = long(s.objects[o].mesh->triangles.size());
      if (tri < n) {
        out[i] = int(o);
        break;
      }
      tri -= n;
    }
  }
  return out;
}

float max_interior_error(const Scene& s, const Image& img, ref::ReferenceOptions options) {
  ref::FloatImage want = ref::render_reference(s, options);
  std::vector<int> obj = reference_objects(s);
  int w = s.image.width, h = s.image.height;
  float worst = 0;
  int checked = 0;
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      int o = obj[std::size_t(y) * w + x];
      bool interior = o >= 0;
      for (int dy = -1; dy <= 1 && interior; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          interior &= obj[std::size_t(y + dy) * w + x + dx] == o;
      if (!interior)
        continue;
      ++checked;
      for (int c = 0; c < 3; ++c) {
        std::size_t i = 3 * (std::size_t(y) * w + x) + c;
        worst = std::max(worst, std::abs(img.rgb[i] - want.pixels[i]));
      }
    }
  EXPECT_GT(checked, w * h / 4) << "too few interior pixels to compare";
  return worst;
}

} // namespace clr::test
