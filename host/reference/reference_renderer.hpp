// The exact reference renderer: a double-precision ray caster over an Embree
// BVH that evaluates the contract's shading equation (shared/docs/scene-format.md)
// at the true hit point of every camera-ray sample. It is the ground truth the
// rasterizer is measured against; docs/reference-renderer.md lists its
// choices, epsilons and sample patterns, docs/aov.md its AOVs.
#pragma once

#include "image/float_image.hpp"
#include "render/aov.hpp"
#include "render/memory_budget.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <optional>
#include <string_view>

namespace clr::ref {

using clr::FloatImage;

// What each pixel holds: the rasterizer's list (render/aov.hpp, docs/aov.md).
using clr::Aov;
using clr::aov_name;
using clr::parse_aov;

struct ReferenceOptions {
  Aov aov = Aov::color;
  // true: flat and gouraud objects are shaded as the rasterizer must (one
  // evaluation at the centroid / per vertex, interpolated), and
  // render.perspective_correct = false interpolates linearly in screen space.
  // false: the ideal, exact per-pixel Phong at the true hit for every object.
  bool follow_shading_model = true;
  int samples = 0;            // per pixel, a square (1, 4, 16, ...); 0 = scene render.samples
  int area_light_samples = 0; // per area light; 0 = each light's own area.samples
  int max_layers = 0;         // transparent layers kept per sample (nearest first); 0 = all
  // Texture footprint: > 1 (a square) averages each sample's texture maps
  // over that many rays through the sample's cell of the pixel, each meeting
  // the plane of the sample's triangle (the texture integrated over the
  // footprint while the geometry stays sampled at the sample's centre: the
  // ground truth of the rasterizer's texture filters at 1 spp, without the
  // supersampled silhouettes); 0 or 1: one lookup at the hit.
  int texture_samples = 0;
  // true: a light with shadow method "planar" shadows only points lying on
  // its plane (planar-shadow ground truth); false: exact visibility everywhere.
  bool planar_shadows_on_plane_only = false;
  int threads = 0; // rows are spread over this many threads; 0 = hardware concurrency
  // Caps checked before any work (docs/reference-renderer.md, "Limits"): the
  // bytes the render's arrays may take (0 = what the machine has; a larger
  // value is bounded by it too), and the work, pixels x samples per pixel x
  // (1 + light samples), each a ray cast (camera ray or shadow ray per light
  // sample at the nearest surface).
  std::uint64_t memory_limit = 0;
  std::uint64_t max_work = kDefaultMaxWork;
  // 2^32, about 4.3e9: some 20 minutes on 2 cores at the 3.5e6 casts a second
  // measured for scenes/default.json (docs/reference-renderer.md, "Limits").
  static constexpr std::uint64_t kDefaultMaxWork = std::uint64_t(1) << 32;
};

// The buffers a reference render allocates (host memory), each with the knob
// that sizes it, and its work as ReferenceOptions::max_work counts it.
std::vector<PlannedBuffer> reference_buffers(const Scene& scene);
std::uint64_t reference_work(const Scene& scene, const ReferenceOptions& options);

// Epsilons, as fractions of the diagonal D of the scene's world bounding box
// (D = 1 for an empty or single-point scene).
struct ReferenceEpsilons {
  static constexpr double kShadowOffset = 1e-5;      // shadow-ray origin offset along the face normal
  static constexpr double kMinLightDistance = 1e-9;  // s below this: s = this, l = n
  static constexpr double kOnPlane = 1e-5;           // planar_shadows_on_plane_only: |plane distance| <= this
  static constexpr double kAttenuationFloor = 1e-12; // kc + kl*s + kq*s^2 is at least this (absolute)
};

// Linear float RGB, scene.image.width x height, row 0 at the top.
// Throws std::invalid_argument for scenes it cannot render (bad indices,
// degenerate camera, non-square sample count), clr::MemoryError over the
// memory budget, std::invalid_argument over max_work too, and std::runtime_error for
// Embree failures.
FloatImage render_reference(const Scene& scene, const ReferenceOptions& options = {});

} // namespace clr::ref
