// Scene -> the flat arrays the device consumes, built once per scene on the
// host (no per-pixel work): every object's vertices concatenated in
// structure-of-arrays form with each object's range padded to
// CLR_VERTEX_BLOCK, triangles as (v0, v1, v2, object), per-triangle and
// per-vertex material indices, and the device form of materials.
#pragma once

#include "clr_shared.h"
#include "scene/scene.hpp"

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <vector>

namespace clr {

struct ObjectRange {
  std::uint32_t first_vertex = 0, vertex_count = 0; // padded range in the vertex arrays
  std::uint32_t used_vertices = 0;                  // of them, the object's own (the rest is padding)
  std::uint32_t first_tri = 0, tri_count = 0;
  bool transparent = false;
  // The object-space box of its vertices (box_lo > box_hi: none): a view whose
  // frustum the box misses skips the whole object (box_outside_view).
  glm::vec3 box_lo{std::numeric_limits<float>::infinity()}, box_hi{-std::numeric_limits<float>::infinity()};
  // Whether every vertex lies on one plane (within 1e-6 of the box's
  // diagonal): then `plane_point` and the unit `plane_normal` (object space)
  // give it, and a shadow view may leave the object out where it can shadow
  // nothing (object_shadows_nothing, render/view_setup.hpp).
  bool planar = false;
  glm::dvec3 plane_point{0.0}, plane_normal{0.0};
};

struct SceneGeometry {
  std::uint32_t vertex_stride = 0;                // padded vertex count: component k of vertex v at k*stride+v
  std::vector<float> positions;                   // 3 * vertex_stride, object space
  std::vector<float> normals;                     // 3 * vertex_stride, object space (0 where none)
  std::vector<float> uvs;                         // textured scenes: 2 * vertex_stride (u, v; 0 where none), else empty
  std::vector<std::uint32_t> block_object;        // per CLR_VERTEX_BLOCK vertices
  std::vector<std::uint32_t> vertex_material;     // per vertex (Gouraud lighting)
  std::vector<std::array<std::uint32_t, 4>> tris; // v0, v1, v2, object
  std::vector<std::uint32_t> tri_material;
  // Unit face normal per triangle in object space (from the original winding,
  // in double; 0 for zero-area faces). The kernels transform it with the
  // normal matrix, so an axis-aligned face stays exactly axis-aligned.
  std::vector<float> tri_normal; // 4 floats per triangle (x, y, z, 1 if its vertex normals are equal else 0)
  std::vector<ObjectRange> objects;
  std::vector<clr_Material> materials;
  std::uint32_t tri_stride = 0; // triangle count padded to CLR_VERTEX_BLOCK
};

SceneGeometry build_scene_geometry(const Scene& scene);

// The sizes build_scene_geometry arrives at, without building the arrays
// (Gouraud objects still split their vertices by material to count them).
struct GeometryLayout;
GeometryLayout geometry_layout(const Scene& scene);
GeometryLayout geometry_layout(const SceneGeometry& geometry);

} // namespace clr
