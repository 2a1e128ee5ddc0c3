// Small in-memory scenes for tests: a camera, materials, lights and objects
// built from primitives, without a scene file.
#pragma once

#include "scene/primitives.hpp"
#include "scene/scene.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <memory>

namespace clr::test {

inline Scene empty_scene(int w, int h) {
  Scene s;
  s.path = "<test scene>";
  s.image.width = w;
  s.image.height = h;
  s.image.background = glm::vec3(0.1f, 0.2f, 0.3f);
  s.camera.eye = {0, 0, 5};
  s.camera.target = {0, 0, 0};
  s.camera.fov_y_deg = 40;
  s.render.transparency = Transparency::none;
  Material m;
  m.name = "default";
  s.materials.push_back(m);
  return s;
}

inline int add_material(Scene& s, const Material& m) {
  s.materials.push_back(m);
  return int(s.materials.size()) - 1;
}

inline Object& add_object(Scene& s, Mesh mesh, int material, const glm::dmat4& model = glm::dmat4(1.0),
                          Shading shading = Shading::phong) {
  mesh.tri_material.assign(mesh.triangles.size(), 0);
  Object o;
  o.mesh = std::make_shared<Mesh>(std::move(mesh));
  o.model = model;
  o.shading = shading;
  o.material_override = material;
  o.transparent = s.materials.at(std::size_t(material)).alpha < 1.0f; // at: a test's bad index throws
  s.objects.push_back(o);
  return s.objects.back();
}

inline Light point_light(glm::dvec3 pos, float intensity, glm::vec3 color = glm::vec3(1.0f)) {
  Light l;
  l.type = LightType::point;
  l.position = pos;
  l.intensity = intensity;
  l.color = color;
  return l;
}

inline Light directional_light(glm::dvec3 dir, float intensity, glm::vec3 color = glm::vec3(1.0f)) {
  Light l;
  l.type = LightType::directional;
  l.direction = dir;
  l.intensity = intensity;
  l.color = color;
  return l;
}

inline Light ambient_light(float intensity) {
  Light l;
  l.type = LightType::ambient;
  l.intensity = intensity;
  return l;
}

} // namespace clr::test
