// The feature plan: the one place that looks at a scene and decides what runs.
// Passes, buffers (with sizes) and the -D defines of every kernel program
// follow from it; everything downstream reads the plan and re-decides nothing.
// `clraster plan SCENE` and `render --stats` print it.
#pragma once

#include "clraster/clraster.hpp"
#include "render/memory_budget.hpp"
#include "render/shadow_setup.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace clr {

struct PlannedPass {
  std::string name, why;
};
struct PlannedProgram {
  std::string file;
  std::vector<std::string> defines;
  std::string why;
  std::string variant = {}; // "" for the camera view; "depth-only", "mask", "stencil" for light views
};

// The two entries of FeaturePlan::buffers that the budget counts but no
// DeviceBuffer bears as its name: the scene's arrays together, and the image.
inline constexpr const char* kPlannedSceneGeometry = "scene geometry";
inline constexpr const char* kPlannedOutputImage = "output image";

struct PlanOptions {
  std::string aov;                                             // "" = colour
  std::size_t oit_memory_cap = RenderOptions{}.oit_memory_cap; // bytes the transparency node pool may take
  std::uint32_t tile_height = RenderOptions{}.tile_height;     // 16 or 8
};

struct FeaturePlan {
  // What the scene uses.
  bool point = false, spot = false, directional = false;
  bool specular = false, attenuation = false, blinn = false;
  bool phong = false, gouraud = false, flat = false;
  bool perspective_correct = true;
  // Some material has a texture map the shading samples (CLR_HAS_TEXTURES in
  // the shading programs; untextured scenes compile no texture code).
  bool textures = false;
  // The texture buffers are uploaded: for the shading, or for the alpha test
  // of cut-outs (their map_d), which the geometric AOVs run too.
  bool texture_buffers = false;
  std::uint64_t texture_texels = 0;  // the tiled pyramids' texels (render/texture_upload.hpp)
  bool texture_float = false;        // texels as floats (an HDR texture), else 16-bit unorm
  std::uint32_t texture_filters = 0; // the filters (1 << CLR_FILTER_*) and wrap modes (1 << CLR_WRAP_*)
  std::uint32_t texture_wraps = 0;   // of the textured materials: the only ones compiled
  // Some drawn material is a cut-out (alpha_mode mask): the camera's raster
  // runs the alpha test (CLR_ALPHA_MASK); the shadow maps' depth-only raster
  // too when a masked object casts a map shadow. Scenes without compile none.
  bool alpha_mask = false, shadow_alpha_mask = false;
  // False for the geometric AOVs (normal, depth, albedo, triangle-id): no
  // light, shadow or per-vertex/per-face lighting is planned for them.
  bool lit = true;
  int samples = 1, samples_log2 = 0;                 // per pixel; per axis log2
  std::uint32_t tile_h_log2 = 4;                     // screen tiles of 16 x 2^tile_h_log2 samples
  std::uint32_t width = 0, height = 0;               // output pixels
  std::uint32_t sample_width = 0, sample_height = 0; // sample grid
  int color_sets = 1;                                // 1 + shadow slots (Gouraud/flat carry each shadowed light apart)
  // 2 where a drawn Gouraud or flat object has a colour map (map_kd, map_ks,
  // map_ke): each colour set keeps its diffuse (with ambient) and specular
  // parts apart, so the shading multiplies each by its map per sample
  // (CLR_COLOR_PARTS); else 1, the sum alone.
  int color_parts = 1;
  int shadow_slots = 0; // emitters with a shadow method
  bool shadow_maps = false;
  int shadow_volumes = 0; // volume slots (one camera-view pass each)
  int planar_shadows = 0; // planar slots (one camera-view pass each)
  ShadowPlan shadows;     // slots and shadow-map faces
  // Transparency as rendered: none when no object is transparent, for AOVs
  // (they show the nearest surface, unblended) or with method "none".
  Transparency transparency = Transparency::none;
  int max_layers = 16;
  std::string aov;
  int aov_code = 0; // CLR_AOV_*

  // Derived: what runs, what is allocated (device buffers and the host copies
  // a render keeps, each with the knob that sizes it), what is compiled.
  std::vector<PlannedPass> passes;
  std::vector<PlannedBuffer> buffers;
  std::vector<PlannedProgram> programs;

  bool runs_vertex_light() const { return lit && gouraud; }
  bool runs_face_light() const { return lit && flat; }
  const PlannedProgram& program(const std::string& file, const std::string& variant = "") const;
  std::string describe() const; // human-readable, one item per line
};

// The depth-only variant of vertex.cl, setup.cl and raster.cl (light views and
// shadow geometry): the plan lists it, the passes and test harnesses build it.
inline std::vector<std::string> depth_only_defines() {
  return {"CLR_DEPTH_ONLY"};
}

FeaturePlan make_feature_plan(const Scene& scene, const PlanOptions& options = {});

// RenderOptions::tile_height (8 or 16, else an error) as log2, and the defines
// every program of a renderer with that tile height is built with (the
// ProgramCache adds them: the passes' own defines leave them out).
std::uint32_t tile_height_log2(std::uint32_t tile_height);
std::vector<std::string> tile_height_defines(std::uint32_t tile_height);
// RenderOptions::lanes resolved (16 or 8; 0 is the width measured fastest;
// anything else is an error).
std::uint32_t kernel_lanes(std::uint32_t requested);
// The same for a scene whose flattened geometry is already built (the
// renderer): its layout sizes the buffers.
struct GeometryLayout;
FeaturePlan make_feature_plan(const Scene& scene, const PlanOptions& options, const GeometryLayout& layout);

} // namespace clr
