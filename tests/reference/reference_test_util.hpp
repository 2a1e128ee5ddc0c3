// In-code scenes for the reference-renderer tests: a finely tessellated
// sphere, quads, boxes, cameras and materials, built directly as clr::Scene
// (no scene files), plus pixel helpers.
#pragma once

#include "image/float_image.hpp"
#include "scene/scene.hpp"

#include <cmath>
#include <glm/glm.hpp>
#include <memory>
#include <numbers>
#include <vector>

namespace clr::test {

inline Material matte(glm::vec3 kd, glm::vec3 ks = glm::vec3(0.0f), float ns = 32.0f) {
  Material m;
  m.kd = kd;
  m.ka = glm::vec3(0.0f);
  m.ks = ks;
  m.ns = ns;
  return m;
}

inline Material emissive(glm::vec3 ke, float alpha = 1.0f) {
  Material m = matte(glm::vec3(0.0f));
  m.ke = ke;
  m.alpha = alpha;
  return m;
}

// A UV sphere with exact (analytic) vertex normals, counter-clockwise from outside.
inline std::shared_ptr<Mesh> uv_sphere(double radius, int segments, int rings, std::uint32_t material = 0) {
  auto mesh = std::make_shared<Mesh>();
  mesh->source = "test:sphere";
  for (int r = 0; r <= rings; ++r) {
    const double theta = std::numbers::pi * r / rings; // from +y down
    for (int s = 0; s <= segments; ++s) {
      const double phi = 2.0 * std::numbers::pi * s / segments;
      const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
      mesh->positions.push_back(glm::vec3(radius * n));
      mesh->normals.push_back(glm::vec3(n));
    }
  }
  const auto at = [&](int r, int s) { return static_cast<unsigned>(r * (segments + 1) + s); };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      if (r > 0)
        mesh->triangles.push_back({at(r, s), at(r + 1, s), at(r, s + 1)});
      if (r < rings - 1)
        mesh->triangles.push_back({at(r, s + 1), at(r + 1, s), at(r + 1, s + 1)});
    }
  mesh->tri_material.assign(mesh->triangles.size(), material);
  return mesh;
}

// The quad p0 p1 p2 p3 (counter-clockwise seen from the front), two triangles.
inline std::shared_ptr<Mesh> quad(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, std::uint32_t material = 0) {
  auto mesh = std::make_shared<Mesh>();
  mesh->source = "test:quad";
  mesh->positions = {p0, p1, p2, p3};
  const glm::vec3 n = glm::normalize(glm::cross(p1 - p0, p2 - p0));
  mesh->normals.assign(4, n);
  mesh->triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh->tri_material.assign(2, material);
  return mesh;
}

// The square [-h, h] x [-h, h] in the plane y = `y`, facing +y.
inline std::shared_ptr<Mesh> floor_quad(float h, float y = 0.0f, std::uint32_t material = 0) {
  return quad({-h, y, h}, {h, y, h}, {h, y, -h}, {-h, y, -h}, material);
}

// An axis-aligned box with flat per-face normals (24 vertices).
inline std::shared_ptr<Mesh> box(glm::vec3 lo, glm::vec3 hi, std::uint32_t material = 0) {
  auto mesh = std::make_shared<Mesh>();
  mesh->source = "test:box";
  const auto face = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    const unsigned base = static_cast<unsigned>(mesh->positions.size());
    mesh->positions.insert(mesh->positions.end(), {a, b, c, d});
    mesh->normals.insert(mesh->normals.end(), 4, glm::normalize(glm::cross(b - a, c - a)));
    mesh->triangles.push_back({base, base + 1, base + 2});
    mesh->triangles.push_back({base, base + 2, base + 3});
  };
  const float x0 = lo.x, y0 = lo.y, z0 = lo.z, x1 = hi.x, y1 = hi.y, z1 = hi.z;
  face({x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, {x0, y1, z0}); // +y
  face({x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}); // -y
  face({x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}); // +z
  face({x1, y0, z0}, {x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}); // -z
  face({x1, y0, z1}, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}); // +x
  face({x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}); // -x
  mesh->tri_material.assign(mesh->triangles.size(), material);
  return mesh;
}

inline Object object_of(std::shared_ptr<const Mesh> mesh, Shading shading = Shading::phong) {
  Object o;
  o.mesh = std::move(mesh);
  o.shading = shading;
  return o;
}

// An empty scene of w x h pixels, perspective camera at `eye` looking at the origin.
inline Scene basic_scene(int w, int h, glm::dvec3 eye = {0, 0, 5}, double fov_y = 45) {
  Scene s;
  s.image.width = w;
  s.image.height = h;
  s.camera.eye = eye;
  s.camera.target = {0, 0, 0};
  s.camera.fov_y_deg = fov_y;
  s.render.transparency = Transparency::none;
  return s;
}

// An orthographic camera looking straight down -y from height 10 at the
// origin: image x is world +x, image y (down) is world +z; the view is
// `extent` world units high.
inline void top_down_ortho(Scene& s, double extent) {
  s.camera.projection = Projection::orthographic;
  s.camera.eye = {0, 10, 0};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, -1};
  s.camera.ortho_height = extent;
  s.camera.near = 0.1;
  s.camera.far = 100;
}

// World (x, z) of the centre of pixel (px, py) for top_down_ortho.
inline glm::dvec2 top_down_point(const Scene& s, double px, double py) {
  const double half_h = 0.5 * s.camera.ortho_height;
  const double half_w = half_h * s.image.width / s.image.height;
  const double ndc_x = 2.0 * (px + 0.5) / s.image.width - 1.0;
  const double ndc_y = 1.0 - 2.0 * (py + 0.5) / s.image.height;
  return {ndc_x * half_w, -ndc_y * half_h};
}

inline Light directional(glm::dvec3 direction, float intensity = 1.0f) {
  Light l;
  l.type = LightType::directional;
  l.direction = direction;
  l.intensity = intensity;
  return l;
}

inline Light point_light(glm::dvec3 position, float intensity = 1.0f) {
  Light l;
  l.type = LightType::point;
  l.position = position;
  l.intensity = intensity;
  return l;
}

inline glm::dvec3 rgb(const FloatImage& img, int x, int y) {
  return {img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2)};
}

} // namespace clr::test
