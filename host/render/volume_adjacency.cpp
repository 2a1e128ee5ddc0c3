#include "render/volume_adjacency.hpp"

#include <array>
#include <cstring>
#include <map>

namespace clr {
namespace {

using Point = std::array<std::uint32_t, 3>; // exact float bits

Point point_of(const SceneGeometry& g, std::uint32_t v) {
  Point p;
  for (int k = 0; k < 3; ++k) {
    float f = g.positions[std::size_t(k) * g.vertex_stride + v];
    std::memcpy(&p[k], &f, 4);
  }
  return p;
}

struct EdgeUse {
  std::uint32_t tri;
  int edge;
  bool forward; // runs from the smaller to the larger endpoint
};

} // namespace

std::vector<cl_int4> triangle_adjacency(const SceneGeometry& g) {
  std::vector<cl_int4> adj(g.tris.size(), cl_int4{{-1, -1, -1, 0}});
  for (const ObjectRange& o : g.objects) {
    std::map<std::pair<Point, Point>, std::vector<EdgeUse>> edges;
    for (std::uint32_t t = o.first_tri; t < o.first_tri + o.tri_count; ++t)
      for (int k = 0; k < 3; ++k) {
        Point a = point_of(g, g.tris[t][std::size_t(k)]), b = point_of(g, g.tris[t][std::size_t((k + 1) % 3)]);
        if (a == b)
          continue; // degenerate edge: no neighbour
        bool forward = a < b;
        edges[forward ? std::pair{a, b} : std::pair{b, a}].push_back({t, k, forward});
      }
    for (const auto& [key, uses] : edges) {
      if (uses.size() != 2)
        continue; // boundary or non-manifold
      const EdgeUse &u = uses[0], &v = uses[1];
      adj[u.tri].s[u.edge] = int(v.tri);
      adj[v.tri].s[v.edge] = int(u.tri);
      if (u.forward == v.forward) { // same direction: inconsistent winding
        adj[u.tri].s[3] |= 1 << u.edge;
        adj[v.tri].s[3] |= 1 << v.edge;
      }
    }
  }
  return adj;
}

std::vector<std::uint32_t> closed_objects(const SceneGeometry& g, const std::vector<cl_int4>& adj) {
  std::vector<std::uint32_t> closed(g.objects.size(), 1);
  for (std::size_t o = 0; o < g.objects.size(); ++o) {
    const ObjectRange& r = g.objects[o];
    for (std::uint32_t t = r.first_tri; t < r.first_tri + r.tri_count && closed[o]; ++t) {
      const auto& v = g.tris[t];
      if (v[0] == v[1] && v[1] == v[2])
        continue; // collapsed zero-area triangle: no edges
      for (int k = 0; k < 3; ++k)
        if (adj[t].s[k] < 0 || ((adj[t].s[3] >> k) & 1))
          closed[o] = 0; // boundary, non-manifold or inconsistently wound
    }
  }
  return closed;
}

} // namespace clr
