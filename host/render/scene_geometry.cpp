// Flattening of the scene's objects into device-ready arrays. Gouraud objects
// light each vertex with one material, so their vertices are split where
// triangles of different materials meet; mirrored objects (negative
// determinant) get their winding reversed so their outside stays front-facing.
#include "render/scene_geometry.hpp"

#include "render/buffer_sizes.hpp"
#include "render/texture_upload.hpp"

#include <cmath>
#include <map>
#include <tuple>
#include <utility>

namespace clr {
namespace {

std::uint32_t pad_to_block(std::size_t n) {
  return std::uint32_t((n + CLR_VERTEX_BLOCK - 1) / CLR_VERTEX_BLOCK * CLR_VERTEX_BLOCK);
}

clr_Material device_material(const Material& m) {
  clr_Material d{};
  for (int c = 0; c < 3; ++c) {
    d.ka[c] = m.ka[c];
    d.kd[c] = m.kd[c];
    d.ks[c] = m.ks[c];
    d.ke[c] = m.ke[c];
  }
  d.ns = m.ns;
  d.alpha = m.alpha;
  d.alpha_cutoff = m.masked() ? m.alpha_cutoff : 0.0f;
  return d;
}

// One object's vertex list: mesh vertex index and material per emitted vertex.
struct ObjectVertices {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> source; // (mesh vertex, material)
  std::vector<std::int64_t> face_of;              // Gouraud: the face whose normal replaces a zero normal, or -1
  std::vector<std::array<std::uint32_t, 3>> tris; // indices into `source`
};

bool zero_normal(const Mesh& mesh, std::uint32_t v) {
  return v >= mesh.normals.size() || !(glm::dot(mesh.normals[v], mesh.normals[v]) > 0.0f);
}

ObjectVertices object_vertices(const Object& obj) {
  const Mesh& mesh = *obj.mesh;
  ObjectVertices out;
  bool split = obj.shading == Shading::gouraud;
  // Gouraud lights vertices, so a vertex without a usable normal gets one
  // copy per face, carrying that face's normal (the fallback Phong applies
  // per sample). Key: (vertex, material, face or -1).
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::int64_t>, std::uint32_t> index;
  if (!split)
    for (std::uint32_t v = 0; v < mesh.positions.size(); ++v)
      out.source.emplace_back(v, 0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    std::uint32_t mat = obj.material_of(t);
    std::array<std::uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      std::uint32_t v = mesh.triangles[t][k];
      if (!split) {
        tri[k] = v;
        out.source[v].second = mat; // last writer wins; unused for non-Gouraud
        continue;
      }
      std::int64_t face = zero_normal(mesh, v) ? std::int64_t(t) : -1;
      auto [it, inserted] = index.try_emplace({v, mat, face}, std::uint32_t(out.source.size()));
      if (inserted) {
        out.source.emplace_back(v, mat);
        out.face_of.push_back(face);
      }
      tri[k] = it->second;
    }
    out.tris.push_back(tri);
  }
  return out;
}

// Sets range.planar (and the plane) when every vertex of the object lies on
// the plane of its largest triangle, within 1e-6 of its box's diagonal.
template <class Sources> void find_plane(const Mesh& mesh, const Sources& source, ObjectRange& range) {
  glm::dvec3 lo(range.box_lo), hi(range.box_hi);
  double diagonal = glm::length(hi - lo);
  if (!(diagonal > 0.0) || !std::isfinite(diagonal))
    return;
  glm::dvec3 best(0.0), point(0.0);
  for (const glm::uvec3& t : mesh.triangles) {
    glm::dvec3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
    glm::dvec3 n = glm::cross(b - a, c - a);
    if (glm::dot(n, n) > glm::dot(best, best))
      best = n, point = a;
  }
  if (!(glm::dot(best, best) > 0.0))
    return;
  glm::dvec3 normal = glm::normalize(best);
  for (const auto& s : source)
    if (std::abs(glm::dot(normal, glm::dvec3(mesh.positions[s.first]) - point)) > 1e-6 * diagonal)
      return;
  range.planar = true;
  range.plane_point = point;
  range.plane_normal = normal;
}

void append_object(const Object& obj, std::uint32_t object_index, SceneGeometry& g, std::vector<glm::vec3>& pos,
                   std::vector<glm::vec3>& nrm, std::vector<glm::vec2>* uvs) {
  ObjectVertices ov = object_vertices(obj);
  ObjectRange range;
  range.first_vertex = std::uint32_t(pos.size());
  range.vertex_count = pad_to_block(ov.source.size());
  range.used_vertices = std::uint32_t(ov.source.size());
  range.first_tri = std::uint32_t(g.tris.size());
  range.tri_count = std::uint32_t(ov.tris.size());
  range.transparent = obj.transparent;
  bool mirrored = glm::determinant(glm::dmat3(obj.model)) < 0;
  const Mesh& mesh = *obj.mesh;
  for (std::size_t i = 0; i < ov.source.size(); ++i) {
    auto [v, mat] = ov.source[i];
    pos.push_back(mesh.positions[v]);
    range.box_lo = glm::min(range.box_lo, mesh.positions[v]);
    range.box_hi = glm::max(range.box_hi, mesh.positions[v]);
    if (glm::any(glm::isnan(mesh.positions[v]))) // setup's own tests decide about NaN vertices
      range.box_lo = glm::vec3(-std::numeric_limits<float>::infinity()),
      range.box_hi = glm::vec3(std::numeric_limits<float>::infinity());
    glm::vec3 n = v < mesh.normals.size() ? mesh.normals[v] : glm::vec3(0.0f);
    if (i < ov.face_of.size() && ov.face_of[i] >= 0) {
      glm::uvec3 f = mesh.triangles[std::size_t(ov.face_of[i])];
      glm::vec3 c =
          glm::cross(mesh.positions[f[1]] - mesh.positions[f[0]], mesh.positions[f[2]] - mesh.positions[f[0]]);
      n = glm::dot(c, c) > 0.0f ? glm::normalize(c) : glm::vec3(0.0f);
    }
    nrm.push_back(n);
    g.vertex_material.push_back(mat);
    if (uvs)
      uvs->push_back(v < mesh.uvs.size() ? mesh.uvs[v] : glm::vec2(0.0f));
  }
  if (uvs)
    uvs->resize(range.first_vertex + range.vertex_count, glm::vec2(0.0f));
  pos.resize(range.first_vertex + range.vertex_count, glm::vec3(0.0f));
  nrm.resize(pos.size(), glm::vec3(0.0f));
  g.vertex_material.resize(pos.size(), 0);
  for (std::size_t b = range.first_vertex / CLR_VERTEX_BLOCK; b < pos.size() / CLR_VERTEX_BLOCK; ++b)
    g.block_object.push_back(object_index);
  for (std::size_t t = 0; t < ov.tris.size(); ++t) {
    auto [a, b, c] = ov.tris[t];
    if (mirrored)
      std::swap(b, c);
    // A triangle with exactly zero area in object space (repeated or collinear
    // vertices) has zero area in every view; collapsed to one vertex it is
    // culled by setup at once, instead of being clipped in float into a
    // visible sliver when it crosses the near plane. Its id is kept.
    glm::vec3 e1 = mesh.positions[ov.source[b].first] - mesh.positions[ov.source[a].first];
    glm::vec3 e2 = mesh.positions[ov.source[c].first] - mesh.positions[ov.source[a].first];
    glm::dvec3 n = glm::cross(glm::dvec3(e1), glm::dvec3(e2));
    if (mirrored)
      n = -n; // the swapped winding; the normal matrix of a mirror turns it back outward
    if (glm::cross(e1, e2) == glm::vec3(0.0f))
      b = c = a;
    n = glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0.0);
    // w = 1: the three vertex normals are one (a plane's), so shading takes
    // it as it is instead of interpolating (kernels/lib/shade_sample.clh).
    const glm::vec3 &na = nrm[range.first_vertex + a], &nb = nrm[range.first_vertex + b],
                    &nc = nrm[range.first_vertex + c];
    float same_normals = na == nb && nb == nc && na != glm::vec3(0.0f) ? 1.0f : 0.0f;
    g.tri_normal.insert(g.tri_normal.end(), {float(n.x), float(n.y), float(n.z), same_normals});
    g.tris.push_back({range.first_vertex + a, range.first_vertex + b, range.first_vertex + c, object_index});
    g.tri_material.push_back(obj.material_of(t));
  }
  find_plane(mesh, ov.source, range);
  g.objects.push_back(range);
}

} // namespace

SceneGeometry build_scene_geometry(const Scene& scene) {
  SceneGeometry g;
  std::vector<glm::vec3> pos, nrm;
  std::vector<glm::vec2> uvs;
  const bool textured = scene_has_textures(scene);
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    append_object(scene.objects[i], std::uint32_t(i), g, pos, nrm, textured ? &uvs : nullptr);
  g.vertex_stride = std::uint32_t(pos.size());
  g.positions.resize(3 * pos.size());
  g.normals.resize(3 * pos.size());
  for (std::size_t v = 0; v < pos.size(); ++v)
    for (int k = 0; k < 3; ++k) {
      g.positions[k * pos.size() + v] = pos[v][k];
      g.normals[k * pos.size() + v] = nrm[v][k];
    }
  if (textured) {
    g.uvs.resize(2 * uvs.size());
    for (std::size_t v = 0; v < uvs.size(); ++v) {
      g.uvs[v] = uvs[v].x;
      g.uvs[uvs.size() + v] = uvs[v].y;
    }
  }
  for (const Material& m : scene.materials)
    g.materials.push_back(device_material(m));
  g.tri_stride = pad_to_block(g.tris.size());
  return g;
}

GeometryLayout geometry_layout(const Scene& scene) {
  GeometryLayout l;
  std::size_t tris = 0;
  for (const Object& obj : scene.objects) {
    std::size_t vertices =
        obj.shading == Shading::gouraud ? object_vertices(obj).source.size() : obj.mesh->positions.size();
    l.vertex_stride += pad_to_block(vertices);
    tris += obj.mesh->triangles.size();
  }
  l.tri_count = std::uint32_t(tris);
  l.tri_stride = pad_to_block(tris);
  return l;
}

GeometryLayout geometry_layout(const SceneGeometry& g) {
  return {g.vertex_stride, std::uint32_t(g.tris.size()), g.tri_stride};
}

} // namespace clr
