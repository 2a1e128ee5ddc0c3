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

// View parameters for a camera rendering `width` x `height` samples in tiles
// 2^tile_h_log2 rows high.
clr_ViewParams camera_view_params(const Camera& camera, std::uint32_t width, std::uint32_t height,
                                  std::uint32_t tile_h_log2 = 4);

// One clr_ObjectXform per object for the view `view` (world -> view).
std::vector<clr_ObjectXform> object_xforms(const Scene& scene, const SceneGeometry& geometry, const glm::dmat4& view,
                                           bool cull_back_faces);

// True when the object-space box [lo, hi] (lo > hi: empty) lies, whole, outside
// one plane of the view's frustum (mv: object -> view space): then setup finds
// every triangle of the object outside (kernels/setup.cl, outside_view16), so
// the view may skip the object and the image stays the same. Conservative: a
// box within a relative 1e-5 of a plane, or with an infinite or NaN corner
// value, is kept.
bool box_outside_view(const glm::vec3& lo, const glm::vec3& hi, const glm::dmat4& mv, const clr_ViewParams& view);

// A light as the device sees it: an area light becomes its N point (or spot)
// samples, each with I_l / N and its own shadow slot (docs/scene-format-extensions.md).
struct Emitter {
  LightType type = LightType::point;
  glm::dvec3 position{0.0}, direction{0, -1, 0}; // world space; direction unit
  int scene_light = 0;                           // index into scene.lights
  int sample = 0;                                // area-light sample index (0 for a plain light)
  int slot = -1;                                 // shadow slot, -1: no shadow
};

// PlaneShadowTest::shadows_nothing: true when object `o` is planar
// (ObjectRange::planar) and every vertex of every other object lies on the
// emitter's side of that plane, or on it: a plane
// occludes only points strictly beyond it as seen from the light, so `o`
// shadows nothing and a shadow-map face may leave it out (a floor under the
// scene: most of every face's raster). Its own points lie on the plane; in a
// map it could only shadow them by acne. Conservative: an emitter within
// 1e-9 of the scene's size of the plane (or a directional light parallel to
// it), a vertex beyond it by more than 1e-4 of the scene's size (a mesh
// resting on a floor sinks a little into it), or a non-finite value keeps
// the object.
// Each other object's vertex extent along the plane's normal is kept while
// both objects' transforms stay the same (per-vertex work once, not per
// frame; a box is too loose: a bowl resting on a floor, rotated, has box
// corners below it).
class PlaneShadowTest {
public:
  bool shadows_nothing(const Scene& scene, const SceneGeometry& geometry, std::size_t o, const Emitter& e);

private:
  struct Extent {
    glm::dmat4 model_o{1.0}, model_q{1.0};
    const float* positions = nullptr;
    double lo = 0.0, hi = 0.0, reach = 0.0; // signed distances from the plane; largest distance from its point
    bool valid = false;
  };
  static Extent extent(const SceneGeometry& geometry, std::size_t q, const glm::dmat4& model_q, const glm::dvec3& point,
                       const glm::dvec3& normal, const glm::dmat4& model_o);
  std::vector<std::vector<Extent>> extents_; // [planar object][other object]
};

// The emitter in the view of `view` (world -> view) as shadow geometry takes
// it: its position (w = 1), or for a directional light the unit direction
// its light travels in (w = 0).
glm::dvec4 emitter_in_view(const Emitter& e, const glm::dmat4& view);

// A double vector as the float4 of a kernel argument.
clr_f32x4 to_f32x4(const glm::dvec4& v);

// Every emitter of the scene, in device order (point, spot, directional),
// shadow slots numbered in scene-light order (so the first shadowed light
// owns the first slots, which the `shadow` AOV shows).
std::vector<Emitter> scene_emitters(const Scene& scene);

struct LightSetup {
  std::vector<clr_Light> lights; // point lights, then spot, then directional
  std::vector<Emitter> emitters; // the same order
  clr_ShadeParams params{};
};

LightSetup light_setup(const Scene& scene, const glm::dmat4& view);

// World-space bounding box of every object (for fitting shadow views).
struct Bounds {
  glm::dvec3 lo{0.0}, hi{0.0};
  bool empty = true;
  glm::dvec3 centre() const { return 0.5 * (lo + hi); }
  double radius() const { return 0.5 * glm::length(hi - lo); }
};
Bounds scene_bounds(const Scene& scene, bool casters_only);

} // namespace clr
