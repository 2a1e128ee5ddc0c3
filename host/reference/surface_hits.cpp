// Consumes Embree's triangle ids for a camera ray; produces exact double
// coverage, hit points, barycentrics and facing for those triangles and their
// vertex neighbours, filtered by cull mode and the near/far planes and sorted
// by (depth, triangle id) for blending.
#include "reference/surface_hits.hpp"

#include <algorithm>
#include <cmath>

namespace clr::ref {
namespace {

// Image-space gradient (d/dx, d/dy, y down) of edge function j->k, up to a
// positive factor. Perspective: e = dot(d, cross(A_j, A_k)) with d affine in
// the image point; orthographic: the origin moves, de/do = cross(d, P_k - P_j).
glm::dvec2 edge_gradient(const CameraFrame& camera, const Ray& ray, const glm::dvec3& cross_jk, const glm::dvec3& pj,
                         const glm::dvec3& pk) {
  const glm::dvec3 g = camera.orthographic() ? glm::cross(ray.dir, pk - pj) : cross_jk;
  return {glm::dot(camera.right(), g), -glm::dot(camera.up(), g)};
}

// Whether a sample on edge i (its edge function exactly 0) is covered:
// the top-left rule, as nudging the sample by (eps, eps^2).
bool on_edge_covered(const glm::dvec2& inside_gradient) {
  return inside_gradient.x > 0.0 || (inside_gradient.x == 0.0 && inside_gradient.y > 0.0);
}

} // namespace

std::optional<SurfaceHit> exact_hit(const WorldGeometry& world, const CameraFrame& camera, const Ray& ray,
                                    TriangleRef tri) {
  const WorldObject& wo = world.objects[tri.object];
  const glm::dvec3 p[3] = {wo.vertex(tri.prim, 0), wo.vertex(tri.prim, 1), wo.vertex(tri.prim, 2)};
  // Vertices relative to the ray origin, computed the same way for every
  // triangle, so a shared edge's function is exactly negated in its neighbour.
  const glm::dvec3 a[3] = {p[0] - ray.origin, p[1] - ray.origin, p[2] - ray.origin};
  glm::dvec3 cross[3];
  double e[3];
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    cross[i] = glm::cross(a[j], a[k]);
    e[i] = glm::dot(ray.dir, cross[i]); // edge j->k, opposite vertex i
  }
  const double sum = e[0] + e[1] + e[2]; // = dot(dir, 2 * area * n_g)
  if (sum == 0.0 || !std::isfinite(sum))
    return std::nullopt;
  const double sigma = sum > 0.0 ? 1.0 : -1.0; // inside: sigma * e_i >= 0
  for (int i = 0; i < 3; ++i) {
    if (sigma * e[i] > 0.0)
      continue;
    if (sigma * e[i] < 0.0)
      return std::nullopt;
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    if (!on_edge_covered(sigma * edge_gradient(camera, ray, cross[i], p[j], p[k])))
      return std::nullopt;
  }
  SurfaceHit hit;
  hit.tri = tri;
  hit.id = wo.first_triangle_id + tri.prim;
  hit.bary = {e[0] / sum, e[1] / sum, e[2] / sum};
  hit.p = hit.bary.x * p[0] + hit.bary.y * p[1] + hit.bary.z * p[2];
  hit.t = glm::dot(hit.p - ray.origin, ray.dir);
  hit.front = sum < 0.0; // the ray meets the counter-clockwise side
  return hit;
}

void visible_surfaces(const WorldGeometry& world, const EmbreeBvh& bvh, const CameraFrame& camera, const Ray& ray,
                      std::vector<TriangleRef>& scratch, std::vector<SurfaceHit>& out) {
  scratch.clear();
  out.clear();
  bvh.all_hits(ray.origin, ray.dir, scratch);
  // Embree decides in float; the true owner of a ray near an edge or vertex
  // may be a neighbour it did not report, so test every triangle around the
  // reported one's vertices too.
  const std::size_t reported = scratch.size();
  for (std::size_t r = 0; r < reported; ++r) {
    const TriangleRef tri = scratch[r];
    const WorldObject& wo = world.objects[tri.object];
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t w = wo.weld[wo.mesh->triangles[tri.prim][c]];
      for (std::uint32_t i = wo.ring_begin[w]; i < wo.ring_begin[w + 1]; ++i)
        scratch.push_back({tri.object, wo.ring_tris[i]});
    }
  }
  std::sort(scratch.begin(), scratch.end());
  scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
  for (const TriangleRef& tri : scratch) {
    std::optional<SurfaceHit> hit = exact_hit(world, camera, ray, tri);
    if (!hit || hit->t < 0.0)
      continue;
    if (!hit->front && world.objects[tri.object].object->cull == Cull::back)
      continue;
    hit->depth = camera.depth(hit->p);
    if (!(hit->depth >= camera.near_plane() && hit->depth <= camera.far_plane()))
      continue;
    out.push_back(*hit);
  }
  std::sort(out.begin(), out.end(), [](const SurfaceHit& a, const SurfaceHit& b) {
    return a.depth != b.depth ? a.depth < b.depth : a.id < b.id;
  });
}

} // namespace clr::ref
