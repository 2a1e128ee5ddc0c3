// A mesh file's content, whatever its format (scene-format.md, "meshes"):
// positions and normals as the file gives them, faces split into triangles
// whose corners index both, per-triangle materials and the file's materials.
// build_mesh() then makes the renderer's clr::Mesh for a scene `normals` mode.
#pragma once

#include "scene/scene.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace clr {

struct MeshCorner {
  std::uint32_t v = 0;           // position index (0-based)
  std::uint32_t vn = 0;          // normal index (0-based), or MeshData::kNoNormal
  std::uint32_t vt = UINT32_MAX; // texture coordinate index into MeshData::texcoords (OBJ), or none
};

struct MeshData {
  static constexpr std::uint32_t kNoNormal = UINT32_MAX;
  static constexpr std::uint32_t kDefaultMaterial = UINT32_MAX;

  std::string label;                                 // the file as messages name it
  std::vector<glm::vec3> positions;                  // in file order
  std::vector<glm::vec3> normals;                    // as written (not renormalised)
  std::vector<glm::vec2> uvs;                        // per position (glTF, PLY), or empty
  std::vector<glm::vec2> texcoords;                  // OBJ: the vt list, indexed by corners' vt
  std::vector<std::array<MeshCorner, 3>> triangles;  // faces split as the fan (0, i, i+1)
  std::vector<std::uint32_t> tri_material;           // per triangle: index into materials, or kDefaultMaterial
  std::vector<Material> materials;                   // the file's, named "<label>:<name>"
  std::vector<std::filesystem::path> material_files; // the other files read (MTL; glTF buffers), in order
  std::vector<std::string> unknown_materials;        // names faces use that no material file defines
  std::size_t faces = 0;                             // faces before splitting
  std::string first_corner_without_normal;           // where ("line 7"); empty: every corner has one
  std::vector<std::string> warnings;                 // one line each, naming the file (scene warnings)
  bool all_corners_have_normals() const { return first_corner_without_normal.empty(); }
};

// The renderer's mesh for loaded mesh data under a scene `normals` mode:
//  - file normals (mode `mesh`, or file_or_area when every corner has one):
//    one vertex per distinct (v, vn) pair, normals renormalised (zero stays zero);
//  - computed normals (average/area/angle, or file_or_area without full normals):
//    one vertex per position, in file order, normals from compute_vertex_normals.
// tri_material is copied from `data` (local indices; the scene remaps them).
// Throws SceneError for mode `mesh` when a face corner lacks a normal.
// with_uvs: OBJ texture coordinates (vt) are kept, splitting vertices at UV
// seams (scenes with texture maps ask for them; others keep one vertex per
// position or (position, normal) pair).
Mesh build_mesh(const MeshData& data, NormalSource normals, bool with_uvs = false);

} // namespace clr
