#include "render/scene_motion.hpp"

#include <cstring>
#include <tuple>

namespace clr {
namespace {

bool same_material(const Material& a, const Material& b) {
  return a.name == b.name && a.ka == b.ka && a.kd == b.kd && a.ks == b.ks && a.ke == b.ke && a.ns == b.ns &&
         a.alpha == b.alpha;
}

bool same_light_kind(const Light& a, const Light& b) {
  const Shadow &s = a.shadow, &t = b.shadow;
  const bool same_area = a.area.has_value() == b.area.has_value() &&
                         (!a.area || (a.area->size == b.area->size && a.area->samples == b.area->samples));
  return a.type == b.type && a.cutoff_deg == b.cutoff_deg && a.exponent == b.exponent &&
         a.attenuation == b.attenuation && s.method == t.method && s.resolution == t.resolution && s.bias == t.bias &&
         s.pcf == t.pcf && s.plane == t.plane && same_area;
}

bool mirrored(const Object& o) {
  return glm::determinant(glm::dmat3(o.model)) < 0;
}

bool same_object_kind(const Object& a, const Object& b) {
  return a.mesh == b.mesh && a.shading == b.shading && a.cull == b.cull && a.casts_shadows == b.casts_shadows &&
         a.transparent == b.transparent && a.material_override == b.material_override && mirrored(a) == mirrored(b);
}

template <class T, class F> bool all_pairs(const std::vector<T>& a, const std::vector<T>& b, F same) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i]))
      return false;
  return true;
}

bool same_face(const ShadowFace& a, const ShadowFace& b) {
  return a.light_view == b.light_view && a.map_offset == b.map_offset &&
         std::memcmp(&a.params, &b.params, sizeof a.params) == 0;
}

} // namespace

bool differs_only_in_motion(const Scene& prepared, const Scene& next) {
  const Image &i = prepared.image, &j = next.image;
  const Render &r = prepared.render, &s = next.render;
  return i.width == j.width && i.height == j.height && i.background == j.background &&
         std::tie(r.reflection, r.transparency, r.max_layers, r.samples, r.perspective_correct) ==
             std::tie(s.reflection, s.transparency, s.max_layers, s.samples, s.perspective_correct) &&
         all_pairs(prepared.materials, next.materials, same_material) &&
         all_pairs(prepared.lights, next.lights, same_light_kind) &&
         all_pairs(prepared.objects, next.objects, same_object_kind);
}

bool same_plan_structure(const FeaturePlan& a, const FeaturePlan& b) {
  auto program = [](const PlannedProgram& x, const PlannedProgram& y) {
    return x.file == y.file && x.defines == y.defines && x.variant == y.variant;
  };
  auto pass = [](const PlannedPass& x, const PlannedPass& y) { return x.name == y.name && x.why == y.why; };
  auto buffer = [](const PlannedBuffer& x, const PlannedBuffer& y) {
    return x.name == y.name && x.bytes == y.bytes && x.host == y.host;
  };
  auto slot = [](const ShadowSlot& x, const ShadowSlot& y) {
    return x.method == y.method && x.receivers == y.receivers && x.faces.size() == y.faces.size();
  };
  return all_pairs(a.programs, b.programs, program) && all_pairs(a.passes, b.passes, pass) &&
         all_pairs(a.buffers, b.buffers, buffer) && all_pairs(a.shadows.slots, b.shadows.slots, slot) &&
         a.shadows.map_texels == b.shadows.map_texels;
}

std::vector<bool> unchanged_shadow_maps(const Scene& a, const FeaturePlan& plan_a, const Scene& b,
                                        const FeaturePlan& plan_b) {
  const bool casters_still = all_pairs(
      a.objects, b.objects, [](const Object& x, const Object& y) { return !x.casts_shadows || x.model == y.model; });
  std::vector<bool> out;
  for (std::size_t s = 0; s < plan_a.shadows.slots.size(); ++s)
    out.push_back(casters_still && all_pairs(plan_a.shadows.slots[s].faces, plan_b.shadows.slots[s].faces, same_face));
  return out;
}

} // namespace clr
