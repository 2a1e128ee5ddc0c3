// Consumes the scene camera and image size; produces world-space camera rays
// (OpenGL conventions: right-handed, y up, looking down -z) and view-space
// depth, view vectors and normals for the reference renderer.
#include "reference/camera_rays.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace clr::ref {

CameraFrame::CameraFrame(const Camera& camera, int width, int height)
    : eye_(camera.eye), ortho_(camera.projection == Projection::orthographic), near_(camera.near), far_(camera.far),
      width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("image size must be positive");
  const glm::dvec3 view = camera.target - camera.eye;
  const glm::dvec3 side = glm::cross(view, camera.up);
  if (glm::length(view) <= 0.0 || glm::length(side) <= 1e-12 * glm::length(view) * glm::length(camera.up))
    throw std::invalid_argument("camera: eye equals target or up is parallel to the view direction");
  forward_ = glm::normalize(view);
  right_ = glm::normalize(side);
  up_ = glm::cross(right_, forward_);
  const double aspect = static_cast<double>(width) / height;
  if (ortho_) {
    if (!(camera.ortho_height > 0.0))
      throw std::invalid_argument("camera: orthographic height must be positive");
    half_h_ = 0.5 * camera.ortho_height;
  } else {
    if (!(camera.fov_y_deg > 0.0 && camera.fov_y_deg < 180.0))
      throw std::invalid_argument("camera: fov_y must be in (0, 180)");
    half_h_ = std::tan(0.5 * camera.fov_y_deg * std::numbers::pi / 180.0);
  }
  half_w_ = half_h_ * aspect;
}

Ray CameraFrame::ray_through(double sx, double sy) const {
  const double ndc_x = 2.0 * sx / width_ - 1.0;
  const double ndc_y = 1.0 - 2.0 * sy / height_; // row 0 is the top
  const glm::dvec3 offset = ndc_x * half_w_ * right_ + ndc_y * half_h_ * up_;
  if (ortho_)
    return {eye_ + offset, forward_};
  return {eye_, glm::normalize(forward_ + offset)};
}

glm::dvec3 CameraFrame::view_vector(const glm::dvec3& p) const {
  if (ortho_)
    return -forward_;
  const glm::dvec3 to_eye = eye_ - p;
  const double len = glm::length(to_eye);
  return len > 0.0 ? to_eye / len : -forward_;
}

} // namespace clr::ref
