#include "support/reference_compare.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>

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

namespace {

// 1 where the 3x3 neighbourhood of the pixel holds one value of `v` (borders: 0).
std::vector<std::uint8_t> uniform_neighbourhoods(const std::vector<int>& v, int w, int h) {
  std::vector<std::uint8_t> out(v.size(), 0);
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      int c = v[std::size_t(y) * w + x];
      bool same = true;
      for (int dy = -1; dy <= 1 && same; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          same &= v[std::size_t(y + dy) * w + x + dx] == c;
      out[std::size_t(y) * w + x] = same;
    }
  return out;
}

} // namespace

std::vector<std::uint8_t> interior_pixels(const Scene& s, bool every_layer) {
  int w = s.image.width, h = s.image.height;
  std::vector<std::uint8_t> mask = uniform_neighbourhoods(reference_objects(s), w, h);
  if (!every_layer)
    return mask;
  for (std::size_t o = 0; o < s.objects.size(); ++o) {
    Scene alone = s;
    alone.objects = {s.objects[o]};
    std::vector<int> covered = reference_objects(alone);
    std::vector<std::uint8_t> m = uniform_neighbourhoods(covered, w, h);
    for (std::size_t i = 0; i < mask.size(); ++i)
      mask[i] &= m[i];
  }
  return mask;
}

std::vector<std::uint8_t> shadow_boundary(const Scene& s, std::size_t light) {
  Scene one = s; // `light` becomes the first (only) shadowed light: the shadow AOV shows it
  for (std::size_t i = 0; i < one.lights.size(); ++i)
    if (i != light)
      one.lights[i].shadow.method = ShadowMethod::none;
  ref::ReferenceOptions ro;
  ro.aov = ref::Aov::shadow;
  ro.samples = 16;
  ref::FloatImage vis = ref::render_reference(one, ro);
  int w = s.image.width, h = s.image.height;
  std::vector<std::uint8_t> out(std::size_t(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      bool lit = false, dark = false, partial = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, h - 1);
          float v = vis.pixels[3 * (std::size_t(yy) * w + xx)];
          lit |= v >= 1.0f;
          dark |= v <= 0.0f;
          partial |= v > 0.0f && v < 1.0f;
        }
      out[std::size_t(y) * w + x] = partial || (lit && dark);
    }
  return out;
}

MaskedError masked_error(const Image& got, const ref::FloatImage& want, const std::vector<std::uint8_t>& mask,
                         float threshold) {
  MaskedError e;
  double sq = 0;
  std::size_t n = std::size_t(got.w) * got.h;
  EXPECT_EQ(got.rgb.size(), want.pixels.size());
  for (std::size_t i = 0; i < n && 3 * i + 2 < want.pixels.size(); ++i) {
    if (!mask.empty() && !mask[i])
      continue;
    ++e.pixels;
    float worst = 0;
    for (int c = 0; c < 3; ++c) {
      float d = std::abs(got.rgb[3 * i + c] - want.pixels[3 * i + c]);
      worst = std::max(worst, d);
      sq += double(d) * d;
    }
    e.max_abs = std::max(e.max_abs, worst);
    e.over += worst > threshold;
  }
  double mse = e.pixels ? sq / (3.0 * e.pixels) : 0;
  e.psnr = mse > 0 ? -10.0 * std::log10(mse) : std::numeric_limits<double>::infinity();
  return e;
}

} // namespace clr::test
