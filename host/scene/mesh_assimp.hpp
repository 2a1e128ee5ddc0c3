// glTF 2.0 (.gltf, .glb) and PLY files through assimp (docs/formats.md says
// why this library): the file's meshes (one per glTF primitive), the
// instances of the default scene's node hierarchy with their transforms, and
// its KHR_lights_punctual lights and cameras, checked as the OBJ loader
// checks (indices, counts, finite values). Every problem is a one-line
// SceneError naming the file and the reason. The mesh-loading interface
// (mesh_load.hpp) reads these files as one mesh (the hierarchy flattened);
// a scene's `import` (scene_import.cpp) keeps the instances as objects.
#pragma once

#include "scene/mesh_data.hpp"
#include "scene/read_limits.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace clr {

struct ModelInstance {
  std::uint32_t mesh = 0; // index into ModelFile::meshes
  glm::dmat4 world{1.0};  // mesh space -> file space (the node and its parents)
};

struct ModelCamera {
  std::string name;
  Camera camera; // in file space
};

struct ModelFile {
  std::string label;
  // One per glTF primitive (PLY: one), in mesh space; each holds at most one
  // material (MTL-like: named "<label>:<name>"); PLY vertex colours become
  // per-triangle materials (docs/scene-format-extensions.md, "Model files").
  std::vector<MeshData> meshes;
  std::vector<ModelInstance> instances;     // every (node, mesh) of the default scene, depth first
  std::vector<Light> lights;                // in file space
  std::vector<ModelCamera> cameras;         // in file space, in file order
  std::vector<std::filesystem::path> files; // the file and every file it names that was read (buffers)
  std::vector<std::string> warnings;        // one line each (texture maps not sampled, ...)
};

// Reads `file` (`label` names it in messages); every file it reads, the
// model's external buffers included, goes through read_input_file with the
// mesh cap of `limits`. Throws SceneError.
ModelFile read_model_file(const std::filesystem::path& file, const std::string& label, const ReadLimits& limits);

// The whole model as one mesh in file space: every instance's triangles with
// its transform applied (winding reversed under a mirroring transform), the
// materials of all meshes. Lights and cameras are not part of a mesh.
MeshData flatten_model(const ModelFile& model);

// load_mesh's entry for .gltf, .glb and .ply: read_model_file, then flatten_model.
MeshData load_model_mesh(const std::filesystem::path& file, const std::string& label, const ReadLimits& limits);

} // namespace clr
