// validate_scene_indices: a scene assembled in memory with an index past its
// arrays (material, vertex, per-triangle material, normal count) is a
// SceneError naming the object, before any renderer indexes with it.
#include "scene/scene_indices.hpp"

#include "scene/scene_error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <memory>

namespace clr {
namespace {

using ::testing::HasSubstr;

Scene one_triangle_scene(Mesh mesh, std::int32_t material_override = -1) {
  Scene s;
  s.path = "mem.json";
  s.materials.resize(2);
  Object o;
  mesh.source = "test:tri";
  o.mesh = std::make_shared<Mesh>(std::move(mesh));
  o.material_override = material_override;
  s.objects.push_back(o);
  return s;
}

Mesh triangle() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  return m;
}

std::string indices_error_of(const Scene& s) {
  try {
    validate_scene_indices(s);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneIndices, InRangeIndicesPass) {
  Mesh m = triangle();
  m.tri_material = {1};
  m.normals.assign(3, glm::vec3(0, 0, 1));
  EXPECT_NO_THROW(validate_scene_indices(one_triangle_scene(m)));
  EXPECT_NO_THROW(validate_scene_indices(one_triangle_scene(triangle(), 1)));
}

TEST(SceneIndices, MaterialOverridePastTheMaterials) {
  EXPECT_EQ(indices_error_of(one_triangle_scene(triangle(), 2)),
            "mem.json: objects[0] (test:tri): material 2 out of range (2 materials)");
}

TEST(SceneIndices, PerTriangleMaterialPastTheMaterials) {
  Mesh m = triangle();
  m.tri_material = {7};
  EXPECT_EQ(indices_error_of(one_triangle_scene(m)),
            "mem.json: objects[0] (test:tri): material 7 out of range (2 materials)");
  // An override replaces the mesh's materials, so theirs are not used.
  EXPECT_NO_THROW(validate_scene_indices(one_triangle_scene(m, 0)));
}

TEST(SceneIndices, VertexIndexPastThePositions) {
  Mesh m = triangle();
  m.triangles = {{0, 1, 3}};
  EXPECT_THAT(indices_error_of(one_triangle_scene(m)), HasSubstr("objects[0] (test:tri): vertex index out of range"));
}

TEST(SceneIndices, ArraysOfDifferentLengths) {
  Mesh m = triangle();
  m.normals.assign(2, glm::vec3(0, 0, 1));
  EXPECT_THAT(indices_error_of(one_triangle_scene(m)), HasSubstr("normals and positions differ in count"));
  m = triangle();
  m.tri_material = {0, 0};
  EXPECT_THAT(indices_error_of(one_triangle_scene(m)), HasSubstr("tri_material and triangles differ in count"));
}

TEST(SceneIndices, TrianglesWithoutMaterials) {
  Scene s = one_triangle_scene(triangle());
  s.materials.clear();
  EXPECT_THAT(indices_error_of(s), HasSubstr("the scene has no materials"));
}

} // namespace
} // namespace clr
