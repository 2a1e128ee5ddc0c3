// Every object's mesh transformed to world space in double precision, with the
// per-triangle data the reference needs (face normals, global triangle ids)
// and the scene's world bounds, which set the reference's epsilons.
#pragma once

#include "scene/scene.hpp"

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace clr::ref {

struct WorldObject {
  const Object* object = nullptr;
  const Mesh* mesh = nullptr;
  std::vector<glm::dvec3> positions;    // per vertex, world space
  std::vector<glm::dvec3> normals;      // per vertex, world space, unit or zero (zero: face normal)
  std::vector<glm::dvec3> face_normals; // per triangle, normalize(cross(p1-p0, p2-p0)); zero if degenerate
  std::uint32_t first_triangle_id = 0;  // global id of triangle 0 of this object
  // The triangles around each vertex position (vertices welded by exact world
  // position), CSR: ring_tris[ring_begin[w] .. ring_begin[w+1]) for welded id w.
  std::vector<std::uint32_t> weld;       // per vertex: welded id
  std::vector<std::uint32_t> ring_begin; // per welded id, plus one
  std::vector<std::uint32_t> ring_tris;

  glm::dvec3 vertex(std::uint32_t prim, int corner) const { return positions[mesh->triangles[prim][corner]]; }
};

struct WorldGeometry {
  std::vector<WorldObject> objects; // same order and count as Scene::objects
  glm::dvec3 bounds_min{0.0}, bounds_max{0.0};
  double diagonal = 1.0; // |bounds_max - bounds_min|, 1 when that is 0
  glm::dvec3 centre{0.0};
};

// Global triangle ids number the triangles of object 0 first, then object 1,
// ... in Scene::objects order (the rasterizer's input order and tie-break key).
// Throws std::invalid_argument naming the object for out-of-range vertex or
// material indices and per-vertex arrays of the wrong size.
WorldGeometry build_world_geometry(const Scene& scene);

} // namespace clr::ref
