// Built-in primitives: vertex/triangle counts, extents, analytic normals,
// outward counter-clockwise winding, watertight consistent orientation, and
// the weld + recompute path for `normals` on primitives.
#include "scene/primitives.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <utility>

namespace clr {
namespace {

glm::dvec3 face_normal(const Mesh& m, const glm::uvec3& t) {
  const glm::dvec3 a(m.positions[t[0]]), b(m.positions[t[1]]), c(m.positions[t[2]]);
  return glm::cross(b - a, c - a);
}

glm::dvec3 centroid(const Mesh& m, const glm::uvec3& t) {
  return (glm::dvec3(m.positions[t[0]]) + glm::dvec3(m.positions[t[1]]) + glm::dvec3(m.positions[t[2]])) / 3.0;
}

void expect_well_formed(const Mesh& m, std::size_t vertices, std::size_t triangles) {
  EXPECT_EQ(m.positions.size(), vertices);
  EXPECT_EQ(m.normals.size(), vertices);
  EXPECT_EQ(m.triangles.size(), triangles);
  EXPECT_EQ(m.tri_material.size(), triangles);
  for (const glm::uvec3& t : m.triangles)
    for (int k = 0; k < 3; ++k)
      ASSERT_LT(t[k], m.positions.size());
  for (const glm::vec3& n : m.normals)
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

// Front faces (counter-clockwise) point away from `inside(centroid)`, and the
// vertex normals agree with the face normal.
template <class Inside> void expect_outward(const Mesh& m, Inside inside) {
  for (const glm::uvec3& t : m.triangles) {
    const glm::dvec3 n = face_normal(m, t);
    ASSERT_GT(glm::length(n), 0.0);
    const glm::dvec3 c = centroid(m, t);
    EXPECT_GT(glm::dot(n, c - inside(c)), 0.0) << "triangle " << t[0] << " " << t[1] << " " << t[2];
    for (int k = 0; k < 3; ++k)
      EXPECT_GT(glm::dot(n, glm::dvec3(m.normals[t[k]])), 0.0);
  }
}

// Closed and consistently oriented: every directed edge appears once and its
// reverse once. Positions are welded first (caps and cube faces have own vertices).
void expect_watertight(Mesh m) {
  weld_and_recompute_normals(m, NormalWeighting::angle);
  std::map<std::pair<unsigned, unsigned>, int> edges;
  for (const glm::uvec3& t : m.triangles)
    for (int k = 0; k < 3; ++k)
      ++edges[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, count] : edges) {
    EXPECT_EQ(count, 1) << "edge " << e.first << "-" << e.second;
    EXPECT_EQ(edges.count({e.second, e.first}), 1u) << "open edge " << e.first << "-" << e.second;
  }
}

glm::dvec3 origin(const glm::dvec3&) {
  return glm::dvec3(0.0);
}

TEST(ScenePrimitives, Plane) {
  const Mesh m = make_plane(4, 2);
  expect_well_formed(m, 4, 2);
  EXPECT_EQ(m.source, "primitive:plane");
  for (const glm::vec3& p : m.positions) {
    EXPECT_EQ(p.y, 0.0f);
    EXPECT_EQ(std::abs(p.x), 2.0f);
    EXPECT_EQ(std::abs(p.z), 1.0f);
  }
  for (const glm::uvec3& t : m.triangles)
    EXPECT_GT(face_normal(m, t).y, 0.0); // front face up
  for (const glm::vec3& n : m.normals)
    EXPECT_EQ(n, glm::vec3(0, 1, 0));
}

TEST(ScenePrimitives, Cube) {
  const Mesh m = make_cube({2, 4, 6});
  expect_well_formed(m, 24, 12);
  for (const glm::vec3& p : m.positions) {
    EXPECT_EQ(std::abs(p.x), 1.0f);
    EXPECT_EQ(std::abs(p.y), 2.0f);
    EXPECT_EQ(std::abs(p.z), 3.0f);
  }
  expect_outward(m, origin);
  // Face normals: every normal is an axis direction.
  for (const glm::vec3& n : m.normals)
    EXPECT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f);
  expect_watertight(m);
}

TEST(ScenePrimitives, Sphere) {
  const int segments = 12, rings = 6;
  const Mesh m = make_sphere(2.0, segments, rings);
  expect_well_formed(m, 2 + (rings - 1) * segments, 2 * segments * (rings - 1));
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(glm::length(m.positions[i]), 2.0f, 1e-5f);
    const glm::vec3 expected = m.positions[i] / 2.0f;
    EXPECT_NEAR(glm::length(m.normals[i] - expected), 0.0f, 1e-5f); // analytic normals
  }
  EXPECT_EQ(m.positions.front(), glm::vec3(0, 2, 0)); // poles on y
  EXPECT_EQ(m.positions.back(), glm::vec3(0, -2, 0));
  expect_outward(m, origin);
  expect_watertight(m);
}

TEST(ScenePrimitives, MinimalSphere) {
  const Mesh m = make_sphere(1.0, 3, 2);
  expect_well_formed(m, 5, 6);
  expect_outward(m, origin);
  expect_watertight(m);
}

TEST(ScenePrimitives, Torus) {
  const double radius = 2.0, tube = 0.5;
  const Mesh m = make_torus(radius, tube, 16, 8);
  expect_well_formed(m, 16 * 8, 2 * 16 * 8);
  // The nearest point of the tube's centre circle.
  auto core = [&](const glm::dvec3& p) {
    const glm::dvec3 flat(p.x, 0, p.z);
    return radius * flat / glm::length(flat);
  };
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const glm::dvec3 p(m.positions[i]);
    EXPECT_NEAR(glm::length(p - core(p)), tube, 1e-5);
    EXPECT_NEAR(glm::length(glm::dvec3(m.normals[i]) - (p - core(p)) / tube), 0.0, 1e-5);
  }
  expect_outward(m, core);
  expect_watertight(m);
}

TEST(ScenePrimitives, Cylinder) {
  const int segments = 10;
  const Mesh m = make_cylinder(1.5, 4.0, segments);
  expect_well_formed(m, 2 * segments + 2 * (segments + 1), 4 * segments);
  for (const glm::vec3& p : m.positions)
    EXPECT_LE(std::abs(p.y), 2.0f + 1e-6f);
  // Caps: flat normals; sides: radial normals.
  int up = 0, down = 0;
  for (const glm::vec3& n : m.normals) {
    if (n == glm::vec3(0, 1, 0))
      ++up;
    else if (n == glm::vec3(0, -1, 0))
      ++down;
    else
      EXPECT_NEAR(n.y, 0.0f, 1e-6f);
  }
  EXPECT_EQ(up, segments + 1);
  EXPECT_EQ(down, segments + 1);
  expect_outward(m, origin);
  expect_watertight(m);
}

TEST(ScenePrimitives, RecomputedCubeNormalsAreSmoothAtCorners) {
  Mesh m = make_cube(glm::dvec3(2.0));
  weld_and_recompute_normals(m, NormalWeighting::angle);
  ASSERT_EQ(m.positions.size(), 8u);
  EXPECT_EQ(m.triangles.size(), 12u);
  // Angle weighting: each of the 3 faces at a corner contributes 90 degrees.
  for (std::size_t i = 0; i < 8; ++i) {
    const glm::vec3 expected = glm::normalize(m.positions[i]);
    EXPECT_NEAR(glm::length(m.normals[i] - expected), 0.0f, 1e-6f);
  }
}

TEST(ScenePrimitives, RecomputedSphereNormalsAreCloseToAnalytic) {
  const Mesh analytic = make_sphere(1.0, 32, 16);
  Mesh m = analytic;
  weld_and_recompute_normals(m, NormalWeighting::area);
  ASSERT_EQ(m.positions.size(), analytic.positions.size()); // no seam duplicates to weld
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    EXPECT_GT(glm::dot(m.normals[i], analytic.normals[i]), 0.995f);
}

} // namespace
} // namespace clr
