// Wavefront OBJ meshes (scene-format.md, "meshes"): a file path in, the
// validated geometry, fan-split triangles and MTL materials out (MeshData).
// Every problem is a one-line clr::SceneError naming the OBJ/MTL file and line.
// Scene loading reaches it through load_mesh() (mesh_load.hpp).
#pragma once

#include "scene/mesh_data.hpp"
#include "scene/read_limits.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace clr {

// Reads and validates an OBJ file and the MTL files it names (relative to the
// OBJ's directory). `label` names the file in messages (MTL labels are derived
// from it). Throws SceneError on any malformed, missing or unreadable input.
MeshData load_obj(const std::filesystem::path& file, const std::string& label, const ReadLimits& limits = {});

// The same for OBJ text already read; mtllib files are resolved against `dir`.
MeshData parse_obj(std::string_view text, const std::filesystem::path& dir, const std::string& label,
                   const ReadLimits& limits = {});

} // namespace clr
