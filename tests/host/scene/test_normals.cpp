// Vertex normals (average / area / angle) against hand-computed values on a
// small mesh: two triangles at a right angle with different areas and corner
// angles, a zero-area triangle and an unreferenced vertex.
#include "scene/normals.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <stdexcept>

namespace clr {
namespace {

// A: (p0, p1, p2) in z = 0, normal +z, |cross| = 2, angles 90, 26.57, 63.43 deg.
// B: (p0, p3, p2) in x = 0, normal -x, |cross| = 1, angles 90, 45, 45 deg.
// D: (p0, p4, p1) is collinear (zero area) and must be skipped. p5 is unused.
const std::vector<glm::vec3> positions = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}, {5, 5, 5}};
const std::vector<glm::uvec3> triangles = {{0, 1, 2}, {0, 3, 2}, {0, 4, 1}};

void expect_near(const glm::vec3& a, const glm::vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-6f);
  EXPECT_NEAR(a.y, b.y, 1e-6f);
  EXPECT_NEAR(a.z, b.z, 1e-6f);
}

constexpr float r2 = 0.70710678f; // 1/sqrt(2)

TEST(SceneNormals, AverageSumsUnitFaceNormals) {
  const auto n = compute_vertex_normals(positions, triangles, NormalWeighting::average);
  ASSERT_EQ(n.size(), positions.size());
  expect_near(n[0], {-r2, 0, r2});
  expect_near(n[1], {0, 0, 1});
  expect_near(n[2], {-r2, 0, r2});
  expect_near(n[3], {-1, 0, 0});
}

TEST(SceneNormals, AreaWeightsByCrossProduct) {
  const auto n = compute_vertex_normals(positions, triangles, NormalWeighting::area);
  // (0, 0, 2) + (-1, 0, 0), normalised.
  expect_near(n[0], {-0.4472136f, 0, 0.8944272f});
  expect_near(n[2], {-0.4472136f, 0, 0.8944272f});
  expect_near(n[1], {0, 0, 1});
  expect_near(n[3], {-1, 0, 0});
}

TEST(SceneNormals, AngleWeightsByCornerAngle) {
  const auto n = compute_vertex_normals(positions, triangles, NormalWeighting::angle);
  // p0: 90 deg in both faces -> the plain average.
  expect_near(n[0], {-r2, 0, r2});
  // p2: atan(2) (63.43 deg) in A, 45 deg in B: (-pi/4, 0, atan 2) normalised.
  expect_near(n[2], {-0.5785901f, 0, 0.8156185f});
}

TEST(SceneNormals, ZeroAreaFacesAndUnusedVerticesGiveZero) {
  for (const auto w : {NormalWeighting::average, NormalWeighting::area, NormalWeighting::angle}) {
    const auto n = compute_vertex_normals(positions, triangles, w);
    expect_near(n[4], {0, 0, 0}); // used only by the collinear triangle
    expect_near(n[5], {0, 0, 0}); // used by nothing
  }
}

TEST(SceneNormals, DegenerateFaceDoesNotDisturbNeighbours) {
  const std::vector<glm::uvec3> without = {triangles[0], triangles[1]};
  for (const auto w : {NormalWeighting::average, NormalWeighting::area, NormalWeighting::angle}) {
    const auto a = compute_vertex_normals(positions, triangles, w);
    const auto b = compute_vertex_normals(positions, without, w);
    for (int i = 0; i < 4; ++i)
      expect_near(a[i], b[i]);
  }
}

TEST(SceneNormals, OppositeFacesCancelToZero) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<glm::uvec3> t = {{0, 1, 2}, {0, 2, 1}};
  for (const auto w : {NormalWeighting::average, NormalWeighting::area, NormalWeighting::angle})
    for (const glm::vec3& n : compute_vertex_normals(p, t, w))
      expect_near(n, {0, 0, 0});
}

TEST(SceneNormals, RepeatedIndexTriangleIsSkipped) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<glm::uvec3> t = {{0, 1, 1}};
  for (const glm::vec3& n : compute_vertex_normals(p, t, NormalWeighting::area))
    expect_near(n, {0, 0, 0});
}

TEST(SceneNormals, ResultsAreUnitLength) {
  for (const auto w : {NormalWeighting::average, NormalWeighting::area, NormalWeighting::angle})
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(glm::length(compute_vertex_normals(positions, triangles, w)[i]), 1.0f, 1e-6f);
}

TEST(SceneNormals, CornerAngle) {
  EXPECT_NEAR(corner_angle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(corner_angle({0, 0, 0}, {1, 0, 0}, {-1, 1e-9, 0}), std::numbers::pi - 1e-9, 1e-15);
  EXPECT_EQ(corner_angle({0, 0, 0}, {0, 0, 0}, {0, 1, 0}), 0.0);
}

TEST(SceneNormals, ZeroAreaTest) {
  EXPECT_TRUE(is_zero_area({0, 0, 0}, {1, 0, 0}, {2, 0, 0}));
  EXPECT_TRUE(is_zero_area({0, 0, 0}, {0, 0, 0}, {2, 0, 0}));
  EXPECT_FALSE(is_zero_area({0, 0, 0}, {1, 0, 0}, {0, 1e-6, 0}));
}

TEST(SceneNormals, WeightingOfSource) {
  EXPECT_EQ(weighting_of(NormalSource::average), NormalWeighting::average);
  EXPECT_EQ(weighting_of(NormalSource::area), NormalWeighting::area);
  EXPECT_EQ(weighting_of(NormalSource::angle), NormalWeighting::angle);
  EXPECT_THROW(weighting_of(NormalSource::mesh), std::invalid_argument);
}

} // namespace
} // namespace clr
