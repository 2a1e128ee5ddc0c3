// build_scene_geometry's per-triangle mark for shading (tri_normal.w): 1 where
// the triangle's three vertex normals are one nonzero vector, so the shade
// kernel takes that normal without interpolating; 0 wherever they differ or
// are missing (the interpolation, or the face-normal fallback, then decides).
#include "render/scene_geometry.hpp"
#include "support/scene_builder.hpp"

#include <gtest/gtest.h>

namespace clr::test {
namespace {

std::vector<float> same_normal_marks(const Mesh& mesh) {
  Scene s = empty_scene(8, 8);
  add_object(s, mesh, 0);
  SceneGeometry g = build_scene_geometry(s);
  std::vector<float> marks;
  for (std::size_t t = 0; t < g.tris.size(); ++t)
    marks.push_back(g.tri_normal[4 * t + 3]);
  return marks;
}

TEST(SceneGeometry, PlaneWithOneNormalIsMarkedOnEveryTriangle) {
  Mesh plane = make_plane(2, 2);
  plane.normals.assign(plane.positions.size(), glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f)));
  for (float w : same_normal_marks(plane))
    EXPECT_EQ(w, 1.0f);
}

TEST(SceneGeometry, DifferentOrMissingNormalsAreNotMarked) {
  for (float w : same_normal_marks(make_sphere(1.0, 12, 6)))
    EXPECT_EQ(w, 0.0f);
  Mesh plane = make_plane(2, 2);
  plane.normals.assign(plane.positions.size(), glm::vec3(0.0f));
  for (float w : same_normal_marks(plane))
    EXPECT_EQ(w, 0.0f) << "zero normals: the face normal decides";
  plane.normals.clear();
  for (float w : same_normal_marks(plane))
    EXPECT_EQ(w, 0.0f) << "no normals";
  plane.normals.assign(plane.positions.size(), glm::vec3(0, 1, 0));
  plane.normals[plane.triangles[0][1]] = glm::normalize(glm::vec3(0.0f, 1.0f, 1e-3f));
  std::vector<float> marks = same_normal_marks(plane);
  for (std::size_t t = 0; t < plane.triangles.size(); ++t) {
    const glm::uvec3& tri = plane.triangles[t];
    bool uses_it =
        tri[0] == plane.triangles[0][1] || tri[1] == plane.triangles[0][1] || tri[2] == plane.triangles[0][1];
    EXPECT_EQ(marks[t], uses_it ? 0.0f : 1.0f) << "triangle " << t;
  }
}

} // namespace
} // namespace clr::test
