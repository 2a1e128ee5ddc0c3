// The reference renderer's ray queries over Intel Embree 3: every triangle
// a camera ray crosses, and any-hit shadow tests against the shadow casters.
// Embree works in float on geometry re-centred on the scene's bounding box
// (so large world offsets keep their precision); callers recompute exact hits
// in double from the triangle ids returned here.
#pragma once

#include "reference/world_geometry.hpp"

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

struct RTCDeviceTy;
struct RTCSceneTy;

namespace clr::ref {

struct TriangleRef {
  std::uint32_t object = 0; // index into Scene::objects
  std::uint32_t prim = 0;   // triangle index within the object's mesh
  friend bool operator==(const TriangleRef&, const TriangleRef&) = default;
  friend auto operator<=>(const TriangleRef&, const TriangleRef&) = default;
};

struct EmbreeDeviceDeleter {
  void operator()(RTCDeviceTy* device) const;
};
struct EmbreeSceneDeleter {
  void operator()(RTCSceneTy* scene) const;
};

class EmbreeBvh {
public:
  explicit EmbreeBvh(const WorldGeometry& world);

  // Every triangle the ray origin + t*dir, t >= 0, crosses (both faces,
  // every object), each once, in no particular order, appended to `out`.
  void all_hits(const glm::dvec3& origin, const glm::dvec3& dir, std::vector<TriangleRef>& out) const;

  // True when a triangle of an object with casts_shadows crosses the segment
  // origin + t*dir, 0 <= t <= t_max (dir need not be unit). `skip` (the
  // triangle the point lies on; a flat triangle never shadows itself) is ignored.
  // `see_through` (may be null): hits it returns true for, given the hit's
  // barycentrics (b0, b1, b2), do not block (cut-outs in shadow maps).
  using SeeThrough = std::function<bool(TriangleRef, const glm::dvec3&)>;
  bool occluded(const glm::dvec3& origin, const glm::dvec3& dir, double t_max, TriangleRef skip,
                const SeeThrough* see_through = nullptr) const;

private:
  std::unique_ptr<RTCDeviceTy, EmbreeDeviceDeleter> device_;
  std::unique_ptr<RTCSceneTy, EmbreeSceneDeleter> all_;     // every object, collects every hit
  std::unique_ptr<RTCSceneTy, EmbreeSceneDeleter> casters_; // objects with casts_shadows
  glm::dvec3 centre_{0.0};
};

} // namespace clr::ref
