// Vertex normals from triangle geometry: positions and triangles in, one
// normal per vertex out (unit length, or zero where the adjacent faces cancel
// or are all degenerate; the renderer then falls back to the face normal).
#pragma once

#include "scene/scene.hpp"

#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace clr {

enum class NormalWeighting {
  average, // sum of unit face normals (unweighted)
  area,    // sum of cross(p1 - p0, p2 - p0), i.e. weighted by twice the area
  angle,   // unit face normal times the triangle's angle at the vertex
};

// The weighting a scene `normals` value asks for; throws std::invalid_argument
// for NormalSource::mesh / file_or_area, which compute nothing.
NormalWeighting weighting_of(NormalSource source);

// Computes per-vertex normals in double precision. Zero-area triangles are
// skipped; a vertex with no usable face (or whose contributions cancel) gets
// (0, 0, 0). Triangle indices must be < positions.size().
std::vector<glm::vec3> compute_vertex_normals(std::span<const glm::vec3> positions,
                                              std::span<const glm::uvec3> triangles, NormalWeighting weighting);

// The corner angle (radians) at `a` of triangle (a, b, c); 0 for a zero-length edge.
double corner_angle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// True when the triangle has (numerically) zero area: |e1 x e2| <= 1e-12 |e1| |e2|.
bool is_zero_area(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2);

} // namespace clr
