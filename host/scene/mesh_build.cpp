#include "scene/mesh_data.hpp"

#include "scene/normals.hpp"
#include "scene/scene_error.hpp"

#include <cmath>
#include <unordered_map>

namespace clr {
namespace {

glm::vec3 renormalised(const glm::vec3& n) {
  const glm::dvec3 d(n);
  const double len = glm::length(d);
  return len > 0 && std::isfinite(len) ? glm::vec3(d / len) : glm::vec3(0.0f);
}

// The corner's texture coordinates: per position (glTF, PLY) or per corner (OBJ vt; 0 where it has none).
glm::vec2 corner_uv(const MeshData& data, const MeshCorner& c) {
  if (!data.uvs.empty())
    return data.uvs[c.v];
  return c.vt < data.texcoords.size() ? data.texcoords[c.vt] : glm::vec2(0.0f);
}

bool has_uvs(const MeshData& data, bool with_uvs) {
  return !data.uvs.empty() || (with_uvs && !data.texcoords.empty());
}

// One vertex per distinct corner key: (position, normal) and, for OBJ
// texture coordinates, the vt index too (a UV seam splits the vertex).
struct CornerKey {
  std::uint32_t v, vn, vt;
  bool operator==(const CornerKey&) const = default;
};
struct CornerKeyHash {
  std::size_t operator()(const CornerKey& k) const {
    return std::hash<std::uint64_t>()((std::uint64_t(k.v) << 32 | k.vn) ^
                                      (std::uint64_t(k.vt) * 0x9E3779B97F4A7C15ull));
  }
};

Mesh file_normal_mesh(const MeshData& data, bool with_uvs) {
  Mesh mesh;
  const bool uvs = has_uvs(data, with_uvs), split_vt = uvs && data.uvs.empty();
  std::unordered_map<CornerKey, std::uint32_t, CornerKeyHash> vertex_of;
  auto vertex = [&](const MeshCorner& c) {
    const CornerKey key{c.v, c.vn, split_vt ? c.vt : 0u};
    const auto [it, added] = vertex_of.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
    if (added) {
      mesh.positions.push_back(data.positions[c.v]);
      mesh.normals.push_back(renormalised(data.normals[c.vn]));
      if (uvs)
        mesh.uvs.push_back(corner_uv(data, c));
    }
    return it->second;
  };
  for (const auto& t : data.triangles) {
    const std::uint32_t a = vertex(t[0]), b = vertex(t[1]), c = vertex(t[2]);
    mesh.triangles.emplace_back(a, b, c);
  }
  return mesh;
}

Mesh computed_normal_mesh(const MeshData& data, NormalWeighting weighting, bool with_uvs) {
  Mesh mesh;
  mesh.positions = data.positions;
  mesh.uvs = data.uvs;
  for (const auto& t : data.triangles)
    mesh.triangles.emplace_back(t[0].v, t[1].v, t[2].v);
  mesh.normals = compute_vertex_normals(mesh.positions, mesh.triangles, weighting);
  if (!data.uvs.empty() || !has_uvs(data, with_uvs))
    return mesh;
  // OBJ texture coordinates: normals stay per position (smooth across UV
  // seams), vertices split per (position, vt).
  Mesh split;
  std::unordered_map<std::uint64_t, std::uint32_t> vertex_of;
  for (const auto& t : data.triangles) {
    glm::uvec3 tri;
    for (int k = 0; k < 3; ++k) {
      const MeshCorner& c = t[std::size_t(k)];
      const auto [it, added] =
          vertex_of.try_emplace(std::uint64_t(c.v) << 32 | c.vt, static_cast<std::uint32_t>(split.positions.size()));
      if (added) {
        split.positions.push_back(mesh.positions[c.v]);
        split.normals.push_back(mesh.normals[c.v]);
        split.uvs.push_back(corner_uv(data, c));
      }
      tri[k] = it->second;
    }
    split.triangles.push_back(tri);
  }
  return split;
}

} // namespace

Mesh build_mesh(const MeshData& data, NormalSource normals, bool with_uvs) {
  if (normals == NormalSource::mesh && !data.all_corners_have_normals())
    throw SceneError(data.label, data.first_corner_without_normal,
                     "face corner without a normal (vn), but \"normals\": \"mesh\" needs one on every corner");
  const bool from_file =
      normals == NormalSource::mesh || (normals == NormalSource::file_or_area && data.all_corners_have_normals());
  Mesh mesh =
      from_file
          ? file_normal_mesh(data, with_uvs)
          : computed_normal_mesh(
                data, normals == NormalSource::file_or_area ? NormalWeighting::area : weighting_of(normals), with_uvs);
  mesh.source = data.label;
  mesh.tri_material = data.tri_material;
  return mesh;
}

} // namespace clr
