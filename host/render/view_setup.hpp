// Camera and light transforms for one frame, computed in double on the host
// (per object and per light, never per vertex): the world -> view matrix,
// the per-object model-view matrices (composed in double, so a scene far from
// the origin with the camera following keeps float precision), the view
// parameters of the rasterizer and the lights in view space.
#pragma once

#include "clr_shared.h"
#include "render/scene_geometry.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace clr {

glm::dmat4 look_at(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up);

// View parameters for a camera rendering `width` x `height` samples.
clr_ViewParams camera_view_params(const Camera& camera, std::uint32_t width, std::uint32_t height);

// One clr_ObjectXform per object for the view `view` (world -> view).
std::vector<clr_ObjectXform> object_xforms(const Scene& scene, const SceneGeometry& geometry,
                                           const glm::dmat4& view, bool cull_back_faces);

struct LightSetup {
  std::vector<clr_Light> lights; // point lights, then spot, then directional
  std::vector<int> scene_index;  // scene.lights index of each entry
  clr_ShadeParams params{};
};

LightSetup light_setup(const Scene& scene, const glm::dmat4& view);

} // namespace clr
