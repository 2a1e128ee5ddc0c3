// The sections that describe a surface: a named material, and an object's
// transform.
#include "scene/material_maps.hpp"
#include "scene/scene_keys.hpp"
#include "scene/scene_sections.hpp"
#include "scene/scene_values.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace clr::scene_sections {
namespace {

namespace keys = scene_keys;

glm::dmat4 parse_matrix(const jr::Node& node) {
  const std::vector<double> v = node.numbers();
  glm::dmat4 m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      m[c][r] = v[4 * c + r]; // column-major, as the contract says
  if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1)
    node.fail("must be affine: its last row (elements 3, 7, 11, 15) must be 0, 0, 0, 1");
  const glm::dmat3 linear(m);
  const double scale = glm::length(linear[0]) * glm::length(linear[1]) * glm::length(linear[2]);
  if (!(std::abs(glm::determinant(linear)) > 1e-12 * scale))
    node.fail("is singular (its 3x3 part has zero determinant)");
  return m;
}

glm::dmat4 parse_model(const jr::Object& o) {
  if (const auto m = o.get("matrix")) {
    if (o.has("translate") || o.has("rotate") || o.has("scale"))
      m->fail("cannot be combined with translate, rotate or scale");
    return parse_matrix(*m);
  }
  glm::dmat4 model(1.0);
  if (const auto t = o.get("translate"))
    model = glm::translate(model, t->vec3());
  if (const auto r = o.get("rotate")) {
    const std::vector<double> v = r->numbers();
    const glm::dvec3 axis = unit_vector(*r, {v[0], v[1], v[2]});
    model = glm::rotate(model, glm::radians(v[3]), axis);
  }
  if (const auto s = o.get("scale"))
    model = glm::scale(model, parse_scale(*s)); // T * R * S: scale, then rotate, then translate
  return model;
}

} // namespace

glm::dvec3 parse_scale(const jr::Node& node) {
  const glm::dvec3 s = node.is_number() ? glm::dvec3(node.number()) : node.vec3();
  if (s.x == 0 || s.y == 0 || s.z == 0)
    node.fail("a zero scale makes the object degenerate");
  return s;
}

Material parse_material(const jr::Node& node, const std::string& name, const std::filesystem::path& base_dir,
                        TextureCache& textures) {
  const jr::Object o(node, keys::material);
  Material m;
  m.name = name;
  if (const auto kd = o.get("kd"))
    m.kd = glm::vec3(kd->colour());
  m.ka = m.kd; // the contract: ka defaults to kd
  if (const auto ka = o.get("ka"))
    m.ka = glm::vec3(ka->colour());
  if (const auto ks = o.get("ks"))
    m.ks = glm::vec3(ks->colour());
  if (const auto ke = o.get("ke"))
    m.ke = glm::vec3(ke->colour());
  if (const auto ns = o.get("ns"))
    m.ns = static_cast<float>(ns->number());
  if (const auto alpha = o.get("alpha"))
    m.alpha = static_cast<float>(alpha->number());
  m.maps = parse_material_maps(o, base_dir, textures);
  if (const auto mode = o.get("alpha_mode"))
    m.alpha_mode = mode->choose<AlphaMode>(
        {{"blend", AlphaMode::blend}, {"opaque", AlphaMode::opaque}, {"mask", AlphaMode::mask}});
  if (const auto cutoff = o.get("alpha_cutoff")) {
    if (!m.masked())
      cutoff->fail("alpha_cutoff needs alpha_mode \"mask\"");
    m.alpha_cutoff = static_cast<float>(cutoff->number());
  }
  return m;
}

glm::dmat4 parse_transform(const jr::Node& node) {
  const jr::Object o(node, keys::transform);
  const glm::dmat4 model = parse_model(o);
  check_transform_scale(model, node.file(), node.path());
  return model;
}

} // namespace clr::scene_sections
