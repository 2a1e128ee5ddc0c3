// Exact ray/triangle coverage and hits in double precision. Embree names the
// triangles near a camera ray; the exact test (edge functions as scalar triple
// products in double, with the rasterizer's top-left rule for samples exactly
// on an edge, so a shared edge is covered once) decides which the ray really
// crosses, and where. visible_surfaces applies the per-object back-face cull
// and near/far clipping and orders the surfaces by (view depth, triangle id).
#pragma once

#include "reference/camera_rays.hpp"
#include "reference/embree_bvh.hpp"
#include "reference/world_geometry.hpp"

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace clr::ref {

struct SurfaceHit {
  TriangleRef tri;
  std::uint32_t id = 0; // global triangle id
  double t = 0.0;       // along the (unit) ray
  double depth = 0.0;   // view-space depth
  glm::dvec3 p{0.0};    // the hit point
  glm::dvec3 bary{0.0}; // (b0, b1, b2): 3D (perspective-correct) barycentrics
  bool front = true;    // counter-clockwise as seen by the camera
};

// The hit of camera ray `ray` with triangle `tri` if the ray's sample is
// covered: strictly inside, or on an edge that is top-left in image space
// (interior to its right, or below a horizontal edge). Edge-on triangles
// cover nothing.
std::optional<SurfaceHit> exact_hit(const WorldGeometry& world, const CameraFrame& camera, const Ray& ray,
                                    TriangleRef tri);

// Every surface the camera sees along `ray`: culled back faces and hits
// outside [near, far] in view depth removed, sorted nearest first (ties by
// triangle id). `scratch` is reused between calls.
void visible_surfaces(const WorldGeometry& world, const EmbreeBvh& bvh, const CameraFrame& camera, const Ray& ray,
                      std::vector<TriangleRef>& scratch, std::vector<SurfaceHit>& out);

} // namespace clr::ref
