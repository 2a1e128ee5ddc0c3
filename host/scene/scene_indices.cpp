#include "scene/scene_indices.hpp"

#include "scene/scene_error.hpp"

#include <string>

namespace clr {
namespace {

void validate_object(const Scene& scene, std::size_t index, const Object& object) {
  const Mesh& mesh = *object.mesh;
  const std::size_t materials = scene.materials.size();
  auto fail = [&](const std::string& reason) {
    throw SceneError(scene.path, "objects[" + std::to_string(index) + "] (" + mesh.source + ")", reason);
  };
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size())
    fail("normals and positions differ in count");
  if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size())
    fail("uvs and positions differ in count");
  if (!mesh.tri_material.empty() && mesh.tri_material.size() != mesh.triangles.size())
    fail("tri_material and triangles differ in count");
  if (object.material_override >= 0 && std::size_t(object.material_override) >= materials)
    fail("material " + std::to_string(object.material_override) + " out of range (" + std::to_string(materials) +
         " materials)");
  if (materials == 0 && !mesh.triangles.empty())
    fail("the scene has no materials");
  for (const glm::uvec3& t : mesh.triangles)
    if (t.x >= mesh.positions.size() || t.y >= mesh.positions.size() || t.z >= mesh.positions.size())
      fail("vertex index out of range");
  if (object.material_override < 0)
    for (std::uint32_t m : mesh.tri_material)
      if (m >= materials)
        fail("material " + std::to_string(m) + " out of range (" + std::to_string(materials) + " materials)");
}

} // namespace

void validate_scene_indices(const Scene& scene) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].mesh)
      validate_object(scene, i, scene.objects[i]);
}

} // namespace clr
