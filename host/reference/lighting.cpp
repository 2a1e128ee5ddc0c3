// Consumes Scene::lights; produces the ambient sum and the emitter list (area
// lights split by clr::area_light_sample_positions), and evaluates
// att * spot * I_l * (max(0, n.l), spec) exactly as shared/docs/scene-format.md states.
#include "reference/lighting.hpp"

#include "reference/reference_renderer.hpp"
#include "scene/area_light_samples.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace clr::ref {
namespace {

Emitter base_emitter(const Light& light, int index) {
  Emitter e;
  e.type = light.type;
  e.position = light.position;
  const double len = glm::length(light.direction);
  e.direction = len > 0.0 ? light.direction / len : glm::dvec3(0, -1, 0);
  e.intensity = glm::dvec3(light.rgb_intensity());
  e.attenuation = light.attenuation;
  if (light.type == LightType::spot) {
    e.cos_cutoff = light.cos_cutoff();
    e.exponent = light.exponent;
  }
  e.shadow = light.shadow.method;
  e.plane = light.shadow.plane;
  e.light = index;
  return e;
}

double attenuation(const Emitter& e, double s) {
  if (e.type == LightType::directional)
    return 1.0;
  const double denom = e.attenuation.x + e.attenuation.y * s + e.attenuation.z * s * s;
  return 1.0 / std::max(denom, ReferenceEpsilons::kAttenuationFloor);
}

// (cos phi)^exponent inside the cone, 0 outside; 0^0 = 1.
double spot_factor(const Emitter& e, const glm::dvec3& l) {
  if (e.type != LightType::spot)
    return 1.0;
  const double cos_phi = glm::dot(e.direction, -l);
  if (cos_phi < e.cos_cutoff)
    return 0.0;
  return std::pow(std::max(cos_phi, 0.0), e.exponent);
}

double specular_factor(const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& v, double n_dot_l, double ns,
                       Reflection reflection) {
  double base = 0.0;
  if (reflection == Reflection::phong) {
    const glm::dvec3 r = 2.0 * n_dot_l * n - l;
    base = std::max(0.0, glm::dot(v, r));
  } else {
    const glm::dvec3 h = l + v;
    const double len = glm::length(h);
    base = len > 0.0 ? std::max(0.0, glm::dot(n, h / len)) : 0.0;
  }
  return std::pow(base, ns); // std::pow(0, 0) is 1, as the contract wants
}

} // namespace

LightSet expand_lights(const Scene& scene, int area_samples) {
  LightSet set;
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& light = scene.lights[i];
    if (light.type == LightType::ambient) {
      set.ambient += glm::dvec3(light.rgb_intensity());
      continue;
    }
    if (set.first_shadowed_light < 0 && light.shadow.method != ShadowMethod::none)
      set.first_shadowed_light = static_cast<int>(i);
    const Emitter base = base_emitter(light, static_cast<int>(i));
    if (light.type == LightType::directional || !light.area) {
      set.emitters.push_back(base);
      continue;
    }
    const int n = area_samples > 0 ? area_samples : light.area->samples;
    const std::vector<glm::dvec3> points = area_light_sample_positions(light, n);
    for (const glm::dvec3& p : points) {
      Emitter e = base;
      e.position = p;
      e.intensity /= static_cast<double>(points.size());
      set.emitters.push_back(e);
    }
  }
  return set;
}

ToLight to_light(const Emitter& e, const glm::dvec3& p, const glm::dvec3& n, double min_distance) {
  if (e.type == LightType::directional)
    return {-e.direction, std::numeric_limits<double>::infinity()};
  const glm::dvec3 d = e.position - p;
  const double s = glm::length(d);
  if (s < min_distance)
    return {n, min_distance};
  return {d / s, s};
}

LightTerms light_terms(const Emitter& e, const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& v, double ns,
                       Reflection reflection, double min_distance) {
  const ToLight tl = to_light(e, p, n, min_distance);
  const double n_dot_l = glm::dot(n, tl.l);
  if (n_dot_l <= 0.0)
    return {}; // no diffuse, and spec = 0 where n.l <= 0
  const double scale = attenuation(e, tl.distance) * spot_factor(e, tl.l);
  if (scale == 0.0)
    return {};
  const glm::dvec3 li = scale * e.intensity;
  return {li * n_dot_l, li * specular_factor(n, tl.l, v, n_dot_l, ns, reflection)};
}

} // namespace clr::ref
