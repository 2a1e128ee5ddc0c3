// Shadow slots and shadow-map views, decided once per scene on the host:
// every emitter with a shadow method gets a slot; map slots get their light
// views (one perspective face for a spot of cutoff <= 60 degrees, a six-face
// cube for point lights and wider spots, one orthographic view fitted to the
// scene bounds for directional lights), each rendered by the depth-only
// pipeline into a face of the shadow-map atlas. Views are in world space, so
// a moving camera never invalidates them; per frame only the camera -> light
// matrices are recomputed (shadow_records).
#pragma once

#include "clr_shared.h"
#include "render/view_setup.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <vector>

namespace clr {

struct ShadowFace {
  glm::dmat4 light_view{1.0}; // world -> light view
  clr_ViewParams params{};    // projection, near/far, size; capacities set by the renderer
  std::uint32_t map_offset = 0;
};

struct ShadowSlot {
  Emitter emitter;
  ShadowMethod method = ShadowMethod::none;
  int resolution = 0, pcf = 1;  // map
  double bias = -1;             // map: world units; < 0: default
  glm::dvec4 plane{0, 1, 0, 0}; // planar (unit normal)
  int planar_bit = -1;          // planar: bit in planar_mask (< 32)
  int volume_plane = -1;        // volume: plane of volume_stencil
  double volume_reach = 0;      // volume: extrusion distance beyond every receiver
  // volume: world-space plane (n, w; n.x + w = 0) beyond every receiver that
  // the far points are extruded onto instead (shadow_setup.cpp,
  // volume_far_plane); 0 where no face of the receivers' box serves.
  glm::dvec4 volume_far_plane{0.0};
  std::vector<int> receivers;    // planar: objects lying in the plane (only they show the shadow)
  std::vector<ShadowFace> faces; // map: 1 or 6
};

struct ShadowPlan {
  std::vector<ShadowSlot> slots; // indexed by slot number
  std::uint64_t map_texels = 0;  // size of the shadow-map atlas
  std::size_t face_count() const;
};

// Shadow-map faces are padded to whole tiles of 16 x 2^tile_h_log2 texels.
ShadowPlan plan_shadows(const Scene& scene, const std::vector<Emitter>& emitters, std::uint32_t tile_h_log2);

// Objects all of whose vertices lie within 1e-5 scene diagonals of `plane`.
std::vector<int> objects_in_plane(const Scene& scene, const glm::dvec4& plane);

// Device records of every slot for a camera whose world -> view matrix is `camera_view`.
void shadow_records(const ShadowPlan& plan, const glm::dmat4& camera_view, std::vector<clr_ShadowLight>& lights,
                    std::vector<clr_ShadowView>& views);

} // namespace clr
