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

Mesh file_normal_mesh(const MeshData& data) {
  Mesh mesh;
  std::unordered_map<std::uint64_t, std::uint32_t> vertex_of;
  auto vertex = [&](const MeshCorner& c) {
    const std::uint64_t key = (std::uint64_t(c.v) << 32) | c.vn;
    const auto [it, added] = vertex_of.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
    if (added) {
      mesh.positions.push_back(data.positions[c.v]);
      mesh.normals.push_back(renormalised(data.normals[c.vn]));
      if (!data.uvs.empty())
        mesh.uvs.push_back(data.uvs[c.v]);
    }
    return it->second;
  };
  for (const auto& t : data.triangles) {
    const std::uint32_t a = vertex(t[0]), b = vertex(t[1]), c = vertex(t[2]);
    mesh.triangles.emplace_back(a, b, c);
  }
  return mesh;
}

Mesh computed_normal_mesh(const MeshData& data, NormalWeighting weighting) {
  Mesh mesh;
  mesh.positions = data.positions;
  mesh.uvs = data.uvs;
  for (const auto& t : data.triangles)
    mesh.triangles.emplace_back(t[0].v, t[1].v, t[2].v);
  mesh.normals = compute_vertex_normals(mesh.positions, mesh.triangles, weighting);
  return mesh;
}

} // namespace

Mesh build_mesh(const MeshData& data, NormalSource normals) {
  if (normals == NormalSource::mesh && !data.all_corners_have_normals())
    throw SceneError(data.label, data.first_corner_without_normal,
                     "face corner without a normal (vn), but \"normals\": \"mesh\" needs one on every corner");
  const bool from_file =
      normals == NormalSource::mesh || (normals == NormalSource::file_or_area && data.all_corners_have_normals());
  Mesh mesh = from_file ? file_normal_mesh(data)
                        : computed_normal_mesh(data, normals == NormalSource::file_or_area ? NormalWeighting::area
                                                                                           : weighting_of(normals));
  mesh.source = data.label;
  mesh.tri_material = data.tri_material;
  return mesh;
}

} // namespace clr
