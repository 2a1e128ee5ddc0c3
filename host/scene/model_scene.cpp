#include "scene/model_scene.hpp"

#include "scene/mesh_load.hpp"
#include "scene/scene_error.hpp"

#include <algorithm>
#include <cmath>

namespace clr {
namespace {

using nlohmann::json;

constexpr double kFrameFovDeg = 40;

// The world-space box of every instance's vertices.
std::pair<glm::dvec3, glm::dvec3> bounds(const ModelFile& m) {
  glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
  for (const ModelInstance& inst : m.instances)
    for (const glm::vec3& p : m.meshes[inst.mesh].positions) {
      const glm::dvec3 w(inst.world * glm::dvec4(glm::dvec3(p), 1.0));
      lo = glm::min(lo, w);
      hi = glm::max(hi, w);
    }
  return {lo, hi};
}

json vec(const glm::dvec3& v) {
  return json::array({v.x, v.y, v.z});
}

// A perspective camera seeing the box's bounding sphere whole in its vertical
// field of view, from the front (+z), a little to the right and above.
json framing_camera(const glm::dvec3& lo, const glm::dvec3& hi) {
  const glm::dvec3 centre = (lo + hi) / 2.0;
  double radius = glm::length(hi - lo) / 2.0;
  if (!(radius > 0))
    radius = 1;
  const double distance = 1.1 * radius / std::sin(kFrameFovDeg / 2 * 3.14159265358979323846 / 180);
  const glm::dvec3 eye = centre + distance * glm::normalize(glm::dvec3(0.5, 0.4, 1.0));
  return {{"eye", vec(eye)},
          {"target", vec(centre)},
          {"up", {0, 1, 0}},
          {"fov_y", kFrameFovDeg},
          {"near", (distance - radius) * 0.5},
          {"far", (distance + radius) * 2}};
}

// Ambient, a key light from the upper left front and a fill from the right.
json default_lights() {
  return json::array({{{"type", "ambient"}, {"color", 0.15}},
                      {{"type", "directional"}, {"direction", {-0.5, -1.0, -0.7}}, {"intensity", 0.8}},
                      {{"type", "directional"}, {"direction", {0.9, -0.3, -0.3}}, {"intensity", 0.3}}});
}

} // namespace

json model_scene_document(const std::filesystem::path& file, const std::string& label, const ReadLimits& limits) {
  const ModelFile model = load_model(file, label, limits);
  const bool has_camera = !model.cameras.empty();
  json doc = {{"format", "clraster-scene/1"},
              {"image", {{"width", 800}, {"height", 600}, {"background", 0.05}}},
              {"import", {{{"file", file.filename().generic_string()}, {"camera", has_camera}}}}};
  if (!has_camera) {
    const auto [lo, hi] = bounds(model);
    doc["camera"] = framing_camera(lo, hi);
  }
  if (model.lights.empty())
    doc["lights"] = default_lights();
  return doc;
}

} // namespace clr
