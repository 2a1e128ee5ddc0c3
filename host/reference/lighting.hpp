// The contract's lights as the reference evaluates them: ambient lights summed
// into I_a, every other light expanded into emitters (one per area-light
// sample), and the per-light terms of the shading equation in double.
#pragma once

#include "scene/scene.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace clr::ref {

struct Emitter {
  LightType type = LightType::point; // point, spot or directional
  glm::dvec3 position{0.0};
  glm::dvec3 direction{0, -1, 0}; // unit, the way the light travels
  glm::dvec3 intensity{0.0};      // I_l = color * intensity, / N for area-light samples
  glm::dvec3 attenuation{0, 0, 1};
  double cos_cutoff = -1.0, exponent = 0.0;
  ShadowMethod shadow = ShadowMethod::none;
  glm::dvec4 plane{0, 1, 0, 0};
  int light = 0; // index into Scene::lights
};

struct LightSet {
  glm::dvec3 ambient{0.0}; // I_a
  std::vector<Emitter> emitters;
  int first_shadowed_light = -1; // index of the first light with a shadow method, -1 if none
};

// `area_samples` > 0 replaces every area light's own sample count.
LightSet expand_lights(const Scene& scene, int area_samples);

// vis-free terms of one emitter: att * spot * I_l * max(0, n.l) and
// att * spot * I_l * spec (times kd and ks by the caller).
struct LightTerms {
  glm::dvec3 diffuse{0.0}, specular{0.0};
  bool nonzero() const { return diffuse != glm::dvec3(0.0) || specular != glm::dvec3(0.0); }
};

// Unit direction from p to the emitter and the distance s (infinite for a
// directional light). A light closer than `min_distance` is taken to sit at
// that distance along the normal n, so l = n and nothing is NaN.
struct ToLight {
  glm::dvec3 l{0.0};
  double distance = 0.0;
};
ToLight to_light(const Emitter& e, const glm::dvec3& p, const glm::dvec3& n, double min_distance);

// The equation's per-light terms at p with unit normal n and view vector v.
LightTerms light_terms(const Emitter& e, const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& v, double ns,
                       Reflection reflection, double min_distance);

} // namespace clr::ref
