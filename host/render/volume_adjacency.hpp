// Edge adjacency of every triangle, for silhouette detection in shadow volumes
// (kernels/shadow_volume.cl): for edge k (v_k -> v_k+1) of each triangle, the
// triangle across it and whether that one runs the edge the same way (an
// inconsistently wound pair). Edges are matched by position, within one
// object, so vertices split by normals or materials still connect. Edges with
// one triangle (open meshes) or more than two (non-manifold) get -1: they are
// always extruded, which keeps every volume closed.
#pragma once

#include "render/scene_geometry.hpp"

#include <CL/opencl.hpp>
#include <vector>

namespace clr {

std::vector<cl_int4> triangle_adjacency(const SceneGeometry& geometry);

// Per object: 1 when every edge of every (non-degenerate) triangle has a
// consistently wound neighbour of the same object (a closed, oriented mesh).
std::vector<std::uint32_t> closed_objects(const SceneGeometry& geometry, const std::vector<cl_int4>& adjacency);

} // namespace clr
