// Consumes a clr::Scene (object-space float meshes, double model matrices);
// produces the world-space double geometry, face normals, global triangle ids
// and bounds used by the reference renderer. Validates indices on the way.
#include "reference/world_geometry.hpp"

#include "scene/scene_indices.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace clr::ref {
namespace {

// Welds vertices with identical world positions and lists, per welded
// vertex, the triangles that use it (the exact hit test looks there for the
// true owner of a ray that Embree's float test put on the wrong side of an edge).
void build_rings(WorldObject& wo) {
  const std::size_t n = wo.positions.size();
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t i = 0; i < n; ++i)
    order[i] = i;
  const auto less = [&](std::uint32_t a, std::uint32_t b) {
    const glm::dvec3 &p = wo.positions[a], &q = wo.positions[b];
    return p.x != q.x ? p.x < q.x : p.y != q.y ? p.y < q.y : p.z < q.z;
  };
  std::sort(order.begin(), order.end(), less);
  wo.weld.assign(n, 0);
  std::uint32_t id = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && less(order[i - 1], order[i]))
      ++id;
    wo.weld[order[i]] = id;
  }
  const std::size_t welded = n == 0 ? 0 : id + 1;
  wo.ring_begin.assign(welded + 1, 0);
  for (const glm::uvec3& t : wo.mesh->triangles)
    for (int c = 0; c < 3; ++c)
      ++wo.ring_begin[wo.weld[t[c]] + 1];
  for (std::size_t w = 0; w < welded; ++w)
    wo.ring_begin[w + 1] += wo.ring_begin[w];
  wo.ring_tris.assign(wo.ring_begin.back(), 0);
  std::vector<std::uint32_t> fill(wo.ring_begin.begin(), wo.ring_begin.end() - 1);
  for (std::uint32_t tri = 0; tri < wo.mesh->triangles.size(); ++tri)
    for (int c = 0; c < 3; ++c)
      wo.ring_tris[fill[wo.weld[wo.mesh->triangles[tri][c]]]++] = tri;
}

WorldObject transform_object(const Object& object) {
  const Mesh& mesh = *object.mesh;
  WorldObject out;
  out.object = &object;
  out.mesh = &mesh;
  // Normals transform with the inverse transpose so they stay perpendicular
  // under non-uniform scale.
  const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(object.model)));
  out.positions.reserve(mesh.positions.size());
  for (const glm::vec3& p : mesh.positions)
    out.positions.push_back(glm::dvec3(object.model * glm::dvec4(glm::dvec3(p), 1.0)));
  out.normals.assign(mesh.positions.size(), glm::dvec3(0.0));
  for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
    const glm::dvec3 n = normal_matrix * glm::dvec3(mesh.normals[i]);
    const double len = glm::length(n);
    if (len > 0.0 && std::isfinite(len))
      out.normals[i] = n / len;
  }
  out.face_normals.reserve(mesh.triangles.size());
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::dvec3 n = glm::cross(out.positions[t.y] - out.positions[t.x], out.positions[t.z] - out.positions[t.x]);
    const double len = glm::length(n);
    out.face_normals.push_back(len > 0.0 && std::isfinite(len) ? n / len : glm::dvec3(0.0));
  }
  build_rings(out);
  return out;
}

} // namespace

WorldGeometry build_world_geometry(const Scene& scene) {
  validate_scene_indices(scene);
  WorldGeometry world;
  glm::dvec3 lo(std::numeric_limits<double>::infinity());
  glm::dvec3 hi(-std::numeric_limits<double>::infinity());
  std::uint64_t next_id = 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& object = scene.objects[i];
    WorldObject wo;
    if (object.mesh) {
      wo = transform_object(object);
    } else {
      wo.object = &object;
    }
    wo.first_triangle_id = static_cast<std::uint32_t>(next_id);
    next_id += object.mesh ? object.mesh->triangles.size() : 0;
    if (next_id > std::numeric_limits<std::uint32_t>::max())
      throw std::invalid_argument("scene has more than 2^32 triangles");
    for (const glm::dvec3& p : wo.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    world.objects.push_back(std::move(wo));
  }
  if (lo.x <= hi.x) {
    world.bounds_min = lo;
    world.bounds_max = hi;
    world.centre = 0.5 * (lo + hi);
    const double d = glm::length(hi - lo);
    world.diagonal = d > 0.0 && std::isfinite(d) ? d : 1.0;
  }
  return world;
}

} // namespace clr::ref
