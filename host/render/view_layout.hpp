// The views of a frame and their indices, decided once per scene: every view
// has its own object transforms (a sub-buffer of ViewBuffers::xforms) and its
// own counters. In order: the camera (opaque objects), every shadow-map face,
// every planar-shadow slot, every volume-shadow slot, then the camera again
// for the transparent objects.
#pragma once

#include "render/feature_plan.hpp"
#include "render/scene_geometry.hpp"
#include "render/view_setup.hpp"

#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

namespace clr {

class ViewLayout {
public:
  ViewLayout() = default;
  explicit ViewLayout(const FeaturePlan& plan);

  static constexpr std::size_t camera() { return 0; }
  std::size_t shadow_face(std::size_t face) const { return 1 + face; }
  std::size_t planar_slot(std::size_t k) const { return 1 + faces_ + k; }
  std::size_t volume_slot(std::size_t k) const { return 1 + faces_ + planar_ + k; }
  bool has_transparent() const { return transparent_; }
  std::size_t transparent() const { return 1 + faces_ + planar_ + volumes_; }
  std::size_t count() const { return transparent() + (transparent_ ? 1 : 0); }

  // Every view's object records for a camera whose world -> view matrix is
  // `camera_view`, view after view in this order, objects_per_view apart.
  // With `camera` (its view parameters), the camera's views also skip the
  // objects whose box misses its frustum.
  std::vector<clr_ObjectXform> object_records(const Scene& scene, const SceneGeometry& geometry,
                                              const ShadowPlan& shadows, const glm::dmat4& camera_view,
                                              const clr_ViewParams* camera = nullptr) const;

private:
  std::size_t faces_ = 0, planar_ = 0, volumes_ = 0;
  bool transparent_ = false;
  // Which planes shadow nothing, kept between frames (a cache: the records
  // are a function of their arguments).
  mutable PlaneShadowTest planes_;
};

} // namespace clr
