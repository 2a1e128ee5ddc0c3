// Generators for the built-in primitives (plane, cube, sphere, torus, cylinder):
// numeric parameters in, object-space triangle meshes with analytic normals out.
// Winding is counter-clockwise seen from outside; angles run from +x towards -z.
#include "scene/primitives.hpp"

#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <tuple>

namespace clr {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Builder {
  Mesh mesh;
  std::uint32_t vertex(const glm::dvec3& p, const glm::dvec3& n) {
    mesh.positions.emplace_back(p);
    mesh.normals.emplace_back(n);
    return static_cast<std::uint32_t>(mesh.positions.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) { mesh.triangles.emplace_back(a, b, c); }
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    triangle(a, b, c);
    triangle(a, c, d);
  }
  Mesh finish(const char* source) {
    mesh.source = std::string("primitive:") + source;
    mesh.tri_material.assign(mesh.triangles.size(), 0);
    return std::move(mesh);
  }
};

// Direction in the xz plane at angle phi, measured from +x towards -z.
glm::dvec3 around_y(double phi) {
  return {std::cos(phi), 0.0, -std::sin(phi)};
}

} // namespace

Mesh make_plane(double sx, double sz) {
  Builder b;
  const double hx = sx / 2, hz = sz / 2;
  const glm::dvec3 up(0, 1, 0);
  const auto v0 = b.vertex({-hx, 0, -hz}, up), v1 = b.vertex({-hx, 0, hz}, up);
  const auto v2 = b.vertex({hx, 0, hz}, up), v3 = b.vertex({hx, 0, -hz}, up);
  b.quad(v0, v1, v2, v3);
  // Texture coordinates span [0, 1] over the plane: u along +x, v along -z.
  b.mesh.uvs = {{0.0f, 1.0f}, {0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}};
  return b.finish("plane");
}

Mesh make_cube(const glm::dvec3& size) {
  // Per face: outward normal n and tangents u, v with u x v = n, so the corner
  // order (-u-v, +u-v, +u+v, -u+v) is counter-clockwise seen from outside.
  struct Face {
    glm::dvec3 n, u, v;
  };
  const Face faces[6] = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                         {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                         {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}};
  const glm::dvec3 half = size / 2.0;
  Builder b;
  for (const Face& f : faces) {
    std::uint32_t c[4];
    const double su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
    for (int k = 0; k < 4; ++k)
      c[k] = b.vertex(half * (f.n + su[k] * f.u + sv[k] * f.v), f.n);
    b.quad(c[0], c[1], c[2], c[3]);
  }
  return b.finish("cube");
}

Mesh make_sphere(double radius, int segments, int rings) {
  Builder b;
  const auto north = b.vertex({0, radius, 0}, {0, 1, 0});
  // ring(i, j): latitude ring i in 1..rings-1 (from the north pole), slice j.
  auto ring = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * segments + j % segments); };
  for (int i = 1; i < rings; ++i) {
    const double theta = std::numbers::pi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const glm::dvec3 n = std::sin(theta) * around_y(kTwoPi * j / segments) + glm::dvec3(0, std::cos(theta), 0);
      b.vertex(radius * n, n);
    }
  }
  const auto south = b.vertex({0, -radius, 0}, {0, -1, 0});
  for (int j = 0; j < segments; ++j) {
    b.triangle(north, ring(1, j), ring(1, j + 1));
    for (int i = 1; i + 1 < rings; ++i)
      b.quad(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1));
    b.triangle(ring(rings - 1, j), south, ring(rings - 1, j + 1));
  }
  return b.finish("sphere");
}

Mesh make_torus(double radius, double tube, int segments, int rings) {
  Builder b;
  for (int i = 0; i < segments; ++i) {
    const glm::dvec3 radial = around_y(kTwoPi * i / segments);
    for (int j = 0; j < rings; ++j) {
      const double v = kTwoPi * j / rings;
      const glm::dvec3 n = std::cos(v) * radial + glm::dvec3(0, std::sin(v), 0);
      b.vertex(radius * radial + tube * n, n);
    }
  }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>((i % segments) * rings + j % rings); };
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < rings; ++j)
      b.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  return b.finish("torus");
}

Mesh make_cylinder(double radius, double height, int segments) {
  Builder b;
  const double h = height / 2;
  const std::uint32_t side = 0; // side vertex (bottom j) = 2j, (top j) = 2j + 1
  for (int j = 0; j < segments; ++j) {
    const glm::dvec3 n = around_y(kTwoPi * j / segments);
    b.vertex(radius * n + glm::dvec3(0, -h, 0), n);
    b.vertex(radius * n + glm::dvec3(0, h, 0), n);
  }
  auto bottom = [&](int j) { return side + static_cast<std::uint32_t>(2 * (j % segments)); };
  for (int j = 0; j < segments; ++j)
    b.quad(bottom(j), bottom(j + 1), bottom(j + 1) + 1, bottom(j) + 1);
  // Caps: own vertices so their normals stay flat (+y on top, -y below).
  for (const double y : {h, -h}) {
    const glm::dvec3 n(0, y > 0 ? 1 : -1, 0);
    const auto centre = b.vertex({0, y, 0}, n);
    for (int j = 0; j < segments; ++j)
      b.vertex(radius * around_y(kTwoPi * j / segments) + glm::dvec3(0, y, 0), n);
    auto rim = [&](int j) { return centre + 1 + static_cast<std::uint32_t>(j % segments); };
    for (int j = 0; j < segments; ++j) {
      if (y > 0)
        b.triangle(centre, rim(j), rim(j + 1));
      else
        b.triangle(centre, rim(j + 1), rim(j));
    }
  }
  return b.finish("cylinder");
}

void weld_and_recompute_normals(Mesh& mesh, NormalWeighting weighting) {
  // Exact float equality: the generators compute shared positions identically.
  auto key = [](const glm::vec3& p) { return std::make_tuple(p.x, p.y, p.z); };
  std::map<std::tuple<float, float, float>, std::uint32_t> index;
  std::vector<std::uint32_t> remap(mesh.positions.size());
  std::vector<glm::vec3> welded;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto [it, added] = index.try_emplace(key(mesh.positions[i]), static_cast<std::uint32_t>(welded.size()));
    if (added)
      welded.push_back(mesh.positions[i]);
    remap[i] = it->second;
  }
  for (glm::uvec3& t : mesh.triangles)
    t = glm::uvec3(remap[t[0]], remap[t[1]], remap[t[2]]);
  mesh.positions = std::move(welded);
  mesh.uvs.clear(); // a welded vertex has no one texture coordinate
  mesh.normals = compute_vertex_normals(mesh.positions, mesh.triangles, weighting);
}

} // namespace clr
