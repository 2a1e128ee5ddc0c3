// The shadow passes of a frame, by method, and the buffers they fill for
// shading: shadow-map faces through the depth-only pipeline into the atlas
// (rebuilt only when the scene or the caller asks; light views are in world
// space), and, per frame after the camera's stages, planar slots into the
// planar mask and volume slots into the stencil planes. Methods the plan does
// not use get no pass; with CLRASTER_WITH_SHADOWS off none are built (the
// plan rejects scenes that need them).
#pragma once

#include "passes/bin_pass.hpp"
#include "passes/clear_pass.hpp"
#include "passes/raster_pass.hpp"
#include "passes/setup_pass.hpp"
#include "passes/vertex_pass.hpp"
#include "render/feature_plan.hpp"
#include "render/frame_buffers.hpp"
#include "render/scene_geometry.hpp"
#include "render/staged_upload.hpp"
#include "render/view_layout.hpp"

#include <memory>
#include <string>
#include <vector>

namespace clr {

class ShadowPlanarPass;
class ShadowVolumePass;

// What the light views of a frame share with the camera's.
struct ShadowFrame {
  Launcher& l;
  ClearPass& clear;
  BinPass& bin;
  const SceneBuffers& scene;
  ViewBuffers& views;
  const ViewLayout& layout;
  std::size_t objects;
};

class ShadowPasses {
public:
  ShadowPasses(ProgramCache& cache, const FeaturePlan& plan);
  ~ShadowPasses();
  ShadowPasses(const ShadowPasses&) = delete;
  ShadowPasses& operator=(const ShadowPasses&) = delete;

  // Once per scene: the atlas, the casters and receivers of the planar slots,
  // the adjacency of the volume casters.
  void prepare(cl::Context& ctx, cl::CommandQueue& q, const Scene& scene, const SceneGeometry& geometry,
               std::uint32_t tri_count);
  // The camera-dependent records (camera view -> light), written without blocking.
  void upload_records(cl::Context& ctx, cl::CommandQueue& q, const glm::dmat4& camera_view);
  void reserve(cl::Context& ctx, const FrameBufferSizes& sizes);
  void invalidate_maps() { maps_valid_.clear(); }
  void invalidate_map(std::size_t slot) {
    if (slot < maps_valid_.size())
      maps_valid_[slot] = false;
  }
  void maps_built() { maps_valid_.assign(plan_.shadows.slots.size(), true); }

  // Every shadow-map face of the slots whose maps the atlas does not hold.
  void enqueue_maps(const ShadowFrame& f, const FrameCapacities& caps);
  // After the camera's vertex stage (planar) and raster (volumes).
  void enqueue_planar(const ShadowFrame& f, const clr_ViewParams& camera, const glm::dmat4& camera_view);
  void enqueue_volumes(const ShadowFrame& f, const clr_ViewParams& camera, const glm::dmat4& camera_view,
                       const cl::Buffer& camera_vis);

  const ShadowBuffers& buffers() const { return buffers_; }
  void report(std::vector<AllocatedBuffer>& out) const;

private:
  void prepare_map_tile_state(cl::Context& ctx, cl::CommandQueue& q);
  void prepare_planar(cl::Context& ctx, cl::CommandQueue& q, const Scene& scene, std::uint32_t tri_count);
  void prepare_volumes(cl::Context& ctx, cl::CommandQueue& q, const Scene& scene, const SceneGeometry& geometry,
                       std::uint32_t tri_count);

  const FeaturePlan& plan_;
  ProgramCache& cache_;
  ShadowBuffers buffers_;
  Staged<clr_ShadowLight> lights_;
  Staged<clr_ShadowView> views_;
  std::vector<bool> maps_valid_;        // per slot: its faces in the atlas are current (empty: none is)
  std::vector<std::string> map_stages_; // per slot: its timing scope
  // The depth-only specialisation of the camera's stages, for map faces.
  std::unique_ptr<VertexPass> depth_vertex_;
  std::unique_ptr<SetupPass> depth_setup_;
  std::unique_ptr<RasterPass> depth_raster_;
  std::unique_ptr<ShadowPlanarPass> planar_;
  std::unique_ptr<ShadowVolumePass> volume_;
};

} // namespace clr
