// The one mesh-loading interface of scene loading: a mesh file in, MeshData
// out, the format chosen by the file's extension (case-insensitive): OBJ by
// its own loader (mesh_obj.hpp), glTF 2.0 and PLY through assimp
// (mesh_assimp.hpp, their node hierarchy flattened into one mesh). Another
// format joins by adding its loader to the table in mesh_load.cpp, and the
// scene loader, the key checks and the messages need no change.
#pragma once

#include "scene/mesh_assimp.hpp"
#include "scene/mesh_data.hpp"
#include "scene/read_limits.hpp"

#include <filesystem>
#include <string>

namespace clr {

// Reads mesh file `file` (`label` names it in messages) with its material
// files. Throws SceneError "<label>: <reason>" for an extension no loader
// reads (naming those that are read), and whatever the format's loader throws.
MeshData load_mesh(const std::filesystem::path& file, const std::string& label, const ReadLimits& limits = {});

// Any mesh file as a model (a scene's `import`, a model rendered directly):
// glTF and PLY with their node instances, lights and cameras; an OBJ as its
// one mesh, instanced once.
ModelFile load_model(const std::filesystem::path& file, const std::string& label, const ReadLimits& limits = {});

// True when `file`'s extension is one load_mesh reads.
bool is_mesh_file(const std::filesystem::path& file);

// "'.obj' (Wavefront OBJ), '.gltf' (glTF 2.0), ...": the formats load_mesh reads, for messages and docs.
std::string supported_mesh_formats();

} // namespace clr
