#include "reference/texture_lookup.hpp"

#include <algorithm>
#include <cmath>

namespace clr::ref {

double wrap_texel(double i, double n, TextureWrap wrap) {
  if (wrap == TextureWrap::clamp)
    return std::clamp(i, 0.0, n - 1);
  if (wrap == TextureWrap::mirror) {
    const double m = i - 2 * n * std::floor(i / (2 * n));
    return m >= n ? 2 * n - 1 - m : m;
  }
  return i - n * std::floor(i / n);
}

glm::dvec4 bilinear_lookup(const TextureImage::Level& l, glm::dvec2 uv, TextureWrap wrap) {
  const double x = uv.x * l.width - 0.5, y = (1 - uv.y) * l.height - 0.5;
  const double x0 = std::floor(x), y0 = std::floor(y), fx = x - x0, fy = y - y0;
  auto at = [&](double tx, double ty) {
    const std::size_t ix = std::size_t(wrap_texel(tx, l.width, wrap)), iy = std::size_t(wrap_texel(ty, l.height, wrap));
    return glm::dvec4(l.texels[iy * std::size_t(l.width) + ix]);
  };
  const glm::dvec4 top = glm::mix(at(x0, y0), at(x0 + 1, y0), fx);
  return glm::mix(top, glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), fx), fy);
}

MapValues material_map_values(const MaterialMaps& maps, glm::dvec2 uv) {
  MapValues v;
  auto lookup = [&](const std::shared_ptr<const TextureImage>& t) {
    return t ? bilinear_lookup(t->levels.front(), uv, maps.wrap) : glm::dvec4(1.0);
  };
  v.kd = glm::dvec3(lookup(maps.kd));
  v.ks = glm::dvec3(lookup(maps.ks));
  v.ke = glm::dvec3(lookup(maps.ke));
  v.d = lookup(maps.d).w;
  return v;
}

bool cut_out(const Material& m, glm::dvec2 uv) {
  if (!m.masked())
    return false;
  const double d = m.maps.d ? bilinear_lookup(m.maps.d->levels.front(), uv, m.maps.wrap).w : 1.0;
  return double(m.alpha) * d < double(m.alpha_cutoff);
}

} // namespace clr::ref
