// Vertex normals for meshes that carry none (or whose scene asks to recompute
// them): positions + triangles in, one normal per vertex out, summed in double
// over the adjacent non-degenerate faces and normalised (scene-format.md, `normals`).
#include "scene/normals.hpp"

#include <cmath>
#include <stdexcept>

namespace clr {

NormalWeighting weighting_of(NormalSource source) {
  switch (source) {
  case NormalSource::average:
    return NormalWeighting::average;
  case NormalSource::area:
    return NormalWeighting::area;
  case NormalSource::angle:
    return NormalWeighting::angle;
  default:
    throw std::invalid_argument("weighting_of: the normal source computes nothing");
  }
}

double corner_angle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 u = b - a, v = c - a;
  if (glm::dot(u, u) == 0.0 || glm::dot(v, v) == 0.0)
    return 0.0;
  // atan2 of |u x v| and u.v stays accurate for angles near 0 and pi, where acos does not.
  return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
}

bool is_zero_area(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2) {
  const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
  // Relative test: float inputs rounded into double leave tiny non-zero crosses on
  // collinear corners, and their "normal" would be noise.
  return glm::length(glm::cross(e1, e2)) <= 1e-12 * glm::length(e1) * glm::length(e2);
}

namespace {

struct Accumulator {
  glm::dvec3 sum{0.0};
  double magnitude = 0.0; // sum of |contribution|, to recognise cancellation
  void add(const glm::dvec3& v) {
    sum += v;
    magnitude += glm::length(v);
  }
  glm::vec3 normal() const {
    const double len = glm::length(sum);
    // Contributions that cancel (to rounding) leave no meaningful direction.
    if (!(len > 1e-9 * magnitude) || !std::isfinite(len))
      return glm::vec3(0.0f);
    return glm::vec3(sum / len);
  }
};

// The three per-corner contributions of one non-degenerate triangle.
void add_triangle(const glm::dvec3 (&p)[3], NormalWeighting weighting, Accumulator* acc[3]) {
  const glm::dvec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
  const glm::dvec3 unit = cross / glm::length(cross);
  for (int k = 0; k < 3; ++k) {
    switch (weighting) {
    case NormalWeighting::average:
      acc[k]->add(unit);
      break;
    case NormalWeighting::area:
      acc[k]->add(cross);
      break;
    case NormalWeighting::angle:
      acc[k]->add(unit * corner_angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]));
      break;
    }
  }
}

} // namespace

std::vector<glm::vec3> compute_vertex_normals(std::span<const glm::vec3> positions,
                                              std::span<const glm::uvec3> triangles, NormalWeighting weighting) {
  std::vector<Accumulator> acc(positions.size());
  for (const glm::uvec3& t : triangles) {
    const glm::dvec3 p[3] = {glm::dvec3(positions[t[0]]), glm::dvec3(positions[t[1]]), glm::dvec3(positions[t[2]])};
    if (is_zero_area(p[0], p[1], p[2]))
      continue;
    Accumulator* corners[3] = {&acc[t[0]], &acc[t[1]], &acc[t[2]]};
    add_triangle(p, weighting, corners);
  }
  std::vector<glm::vec3> normals(positions.size());
  for (std::size_t i = 0; i < acc.size(); ++i)
    normals[i] = acc[i].normal();
  return normals;
}

} // namespace clr
