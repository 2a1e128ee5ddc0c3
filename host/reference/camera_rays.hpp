// The contract's camera as rays: pixel coordinates (x right, y down, pixel
// (i, j) spans [i, i+1) x [j, j+1), centres at half-integers) to world-space
// rays, plus the view-space quantities the reference needs (depth along -z,
// the view vector, world-to-view rotation).
#pragma once

#include "scene/scene.hpp"

#include <glm/glm.hpp>

namespace clr::ref {

struct Ray {
  glm::dvec3 origin, dir; // dir is unit length
};

class CameraFrame {
public:
  // Throws std::invalid_argument for a degenerate camera (eye == target, up
  // parallel to the view direction, non-positive fov/height or image size).
  CameraFrame(const Camera& camera, int width, int height);

  // The ray through image point (sx, sy), in pixels from the top-left corner.
  Ray ray_through(double sx, double sy) const;
  // View-space depth (distance along -z) of a world point.
  double depth(const glm::dvec3& p) const { return glm::dot(p - eye_, forward_); }
  // Unit vector from p towards the viewer: normalize(eye - p) for perspective,
  // the camera's backward axis for orthographic.
  glm::dvec3 view_vector(const glm::dvec3& p) const;
  // World direction to view space (x right, y up, z backwards).
  glm::dvec3 to_view(const glm::dvec3& d) const {
    return {glm::dot(d, right_), glm::dot(d, up_), -glm::dot(d, forward_)};
  }
  bool orthographic() const { return ortho_; }
  const glm::dvec3& right() const { return right_; } // image +x
  const glm::dvec3& up() const { return up_; }       // image -y
  double near_plane() const { return near_; }
  double far_plane() const { return far_; }

private:
  glm::dvec3 eye_, forward_, right_, up_;
  bool ortho_ = false;
  double half_h_ = 1, half_w_ = 1; // perspective: tan(fov/2) (x aspect); ortho: half extents
  double near_ = 0.1, far_ = 100;
  int width_ = 1, height_ = 1;
};

} // namespace clr::ref
