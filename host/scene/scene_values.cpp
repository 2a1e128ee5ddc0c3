#include "scene/scene_values.hpp"

#include "scene/scene_error.hpp"
#include "scene/scene_text.hpp"
#include "scene/value_limits.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace clr {
namespace {

namespace vl = value_limits;

std::string light_path(std::size_t i) {
  return "lights[" + std::to_string(i) + "]";
}

// The largest factor attenuation gives a light: for point and spot lights
// 1 / (kc + kl d + kq d^2) at the shader's minimum distance d, from the
// terms as floats (as the kernels have them), evaluated in double.
double peak_attenuation(const Light& l) {
  if (l.type == LightType::ambient || l.type == LightType::directional)
    return 1;
  const double kc = static_cast<float>(l.attenuation.x), kl = static_cast<float>(l.attenuation.y),
               kq = static_cast<float>(l.attenuation.z), d = vl::kMinLightDistance;
  return 1.0 / (kc + kl * d + kq * d * d);
}

// Every light's colour x intensity (in float, as the renderer forms it) times
// its peak attenuation, summed over the lights: the shading equation's sum
// can reach it where a surface is near each light, so it must stay well
// inside float.
void check_light_radiance(const Scene& scene) {
  double total = 0;
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& l = scene.lights[i];
    const glm::vec3 rgb = l.rgb_intensity();
    const double peak = std::max({rgb.x, rgb.y, rgb.z});
    if (!std::isfinite(peak))
      throw SceneError(scene.path, light_path(i), "color x intensity overflows float");
    total += peak * peak_attenuation(l);
    if (!(total <= vl::kMaxRadiance))
      throw SceneError(scene.path, light_path(i),
                       "the lights' peak radiance (color x intensity" +
                           std::string(l.type == LightType::point || l.type == LightType::spot
                                           ? " x attenuation at the shader's minimum distance " +
                                                 format_number(vl::kMinLightDistance)
                                           : "") +
                           ", summed over the lights so far) reaches " + format_approx(total) + ", over the limit of " +
                           format_number(vl::kMaxRadiance) +
                           " (sums over lights and samples must stay finite in float)");
  }
}

// The largest world-space coordinate of an object: its mesh's bounding box
// transformed by its model matrix.
double world_extent(const Object& o) {
  const std::vector<glm::vec3>& p = o.mesh->positions;
  if (p.empty())
    return 0;
  glm::dvec3 lo(p[0]), hi(p[0]);
  for (const glm::vec3& v : p) {
    lo = glm::min(lo, glm::dvec3(v));
    hi = glm::max(hi, glm::dvec3(v));
  }
  double extent = 0;
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
    const glm::dvec3 w = glm::dvec3(o.model * glm::dvec4(corner, 1.0));
    extent = std::max({extent, std::abs(w.x), std::abs(w.y), std::abs(w.z)});
  }
  return extent;
}

void check_object_extents(const Scene& scene) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (!scene.objects[i].mesh)
      continue;
    const double extent = world_extent(scene.objects[i]);
    if (!(extent <= vl::kMaxCoordinate))
      throw SceneError(scene.path, "objects[" + std::to_string(i) + "]",
                       "reaches " + format_number(extent) + " in world space, beyond the limit of +-" +
                           format_number(vl::kMaxCoordinate) +
                           " for coordinates (distances squared must stay finite in float)");
  }
}

// The largest magnitude of an element (infinity if one is not finite).
double max_element(const glm::dmat3& m) {
  double out = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      out = std::isfinite(m[c][r]) ? std::max(out, std::abs(m[c][r])) : HUGE_VAL;
  return out;
}

} // namespace

void check_transform_scale(const glm::dmat4& model, const std::string& file, const std::string& where) {
  const glm::dmat3 linear(model);
  const double grow = max_element(linear);
  // inverse(L) = inverse(L / g) / g: the determinant of L itself may underflow.
  const double shrink = grow > 0 ? max_element(glm::inverse(linear / grow)) / grow : HUGE_VAL;
  const double limit = vl::kMaxTransformScale;
  if (!(grow <= limit))
    throw SceneError(file, where,
                     "scales by up to " + format_approx(grow) + ", over the limit of " + format_number(limit));
  if (!(shrink <= limit))
    throw SceneError(file, where,
                     "shrinks so much that its inverse (the normal transform) has an element of " +
                         format_approx(shrink) + ", over the limit of " + format_number(limit));
}

void check_scene_values(const Scene& scene) {
  check_light_radiance(scene);
  check_object_extents(scene);
}

} // namespace clr
