// Wavefront OBJ + MTL loading (scene-format.md, "meshes"): a file path in, the
// validated geometry, fan-split triangles and MTL materials out; then a
// clr::Mesh with the vertex layout and normals a scene's `normals` mode asks for.
// Every problem is a one-line clr::SceneError naming the OBJ/MTL file and line.
#pragma once

#include "scene/scene.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace clr {

struct ObjCorner {
  std::uint32_t v = 0;  // position index (0-based)
  std::uint32_t vn = 0; // normal index (0-based), or ObjData::no_normal
};

struct ObjData {
  static constexpr std::uint32_t no_normal = UINT32_MAX;
  static constexpr std::uint32_t default_material = UINT32_MAX;

  std::string label;                               // the file as messages name it
  std::vector<glm::vec3> positions;                // every `v`, in file order
  std::vector<glm::vec3> normals;                  // every `vn`, as written (not renormalised)
  std::vector<std::array<ObjCorner, 3>> triangles; // faces split as the fan (0, i, i+1)
  std::vector<std::uint32_t> tri_material;         // per triangle: index into materials, or default_material
  std::vector<Material> materials;                 // from the mtllib files, named "<label>:<name>"
  std::vector<std::filesystem::path> mtl_files;    // the mtllib files read
  std::vector<std::string> unknown_materials;      // `usemtl` names no MTL defines (faces use the default)
  std::size_t faces = 0;                           // OBJ `f` statements
  std::size_t first_line_without_normal = 0;       // line of the first face with a corner lacking vn; 0: none
  bool all_corners_have_normals() const { return first_line_without_normal == 0; }
};

// Reads and validates an OBJ file and the MTL files it names (relative to the
// OBJ's directory). `label` names the file in messages (MTL labels are derived
// from it). Throws SceneError on any malformed or missing input.
ObjData load_obj(const std::filesystem::path& file, const std::string& label);

// Reads and validates one MTL file; material names as written (not prefixed).
// Absent keys take the contract's defaults (ka defaults to kd); Tr = 1 - d, and
// `d` wins when a material has both.
std::vector<Material> load_mtl(const std::filesystem::path& file, const std::string& label);

// The renderer's mesh for a loaded OBJ under a scene `normals` mode:
//  - file normals (mode `mesh`, or file_or_area when every corner has a vn):
//    one vertex per distinct (v, vn) pair, normals renormalised (zero stays zero);
//  - computed normals (average/area/angle, or file_or_area without full vn):
//    one vertex per OBJ position, in file order, normals from compute_vertex_normals.
// tri_material is copied from `obj` (local indices; the scene remaps them).
// Throws SceneError for mode `mesh` when a face corner lacks a normal.
Mesh build_mesh(const ObjData& obj, NormalSource normals);

} // namespace clr
