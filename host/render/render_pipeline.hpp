// What a clr::Renderer runs: per scene, the plan, the flattened geometry and
// its upload, the passes the plan asks for; per frame, the planned passes in
// order on one in-order queue, one read-back (counters + image), and a
// re-render when a device-sized buffer overflowed, after growing it
// (CudaRaster-style; render/capacity_policy.hpp). Internal: the public
// Renderer is a pimpl over it; tests use it to see the buffers it holds.
#pragma once

#include "cl/device.hpp"
#include "cl/launcher.hpp"
#include "cl/program_cache.hpp"
#include "clraster/clraster.hpp"
#include "render/buffer_sizes.hpp"
#include "render/capacity_policy.hpp"
#include "render/feature_plan.hpp"
#include "render/frame_buffers.hpp"
#include "render/memory_budget.hpp"
#include "render/scene_geometry.hpp"
#include "render/staged_upload.hpp"
#include "render/view_layout.hpp"
#include "render/view_setup.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace clr {

struct CameraPasses;
class ShadowPasses;
class OitPass;

class RenderPipeline {
public:
  explicit RenderPipeline(const RenderOptions& options);
  ~RenderPipeline();
  RenderPipeline(const RenderPipeline&) = delete;
  RenderPipeline& operator=(const RenderPipeline&) = delete;

  void prepare(const Scene& scene);
  // Renderer::update: the moved scene's records, or prepare() when more changed.
  void update(const Scene& scene);
  bool prepared() const { return scene_.has_value(); }
  const Scene& scene() const { return *scene_; }
  RenderResult render_frame(const Camera& camera, const Renderer::FrameOptions& frame);

  const RenderStats& stats() const { return stats_; }
  const FeaturePlan& plan() const { return plan_; }
  std::string device_description() const { return device_.info().describe(); }
  // Every device buffer it holds now, by name (DeviceBuffer::name()).
  std::vector<AllocatedBuffer> allocated_buffers() const;

private:
  clr_ViewParams camera_params(const Camera& camera) const;
  void reserve_frame_buffers(const clr_ViewParams& camera);
  void upload_view_records(const glm::dmat4& camera_view, const LightSetup& lights, const clr_ViewParams& camera);
  void enqueue_frame(Launcher& l, const clr_ViewParams& camera, const LightSetup& lights,
                     const glm::dmat4& camera_view);
  void enqueue_transparent(Launcher& l, const clr_ViewParams& camera, const LightSetup& lights);
  void read_image(RenderResult& result);
  FrameNeeds needs(const std::vector<clr_Counters>& counters) const;
  MemoryCaps current_memory_caps() const;
  void check_grown_buffers() const;
  void record_counters(const std::vector<clr_Counters>& counters);

  RenderOptions options_;
  ClDevice device_;
  ProgramCache cache_;
  RenderStats stats_;
  // The prepared scene and what is decided from it.
  std::optional<Scene> scene_;
  FeaturePlan plan_;
  SceneGeometry geometry_;
  ViewLayout views_;
  CapacityPolicy policy_{0, false};
  FrameCapacities capacities_;
  MemoryCaps memory_caps_; // taken when the scene was prepared
  // Device buffers (render/frame_buffers.hpp) and the passes.
  SceneBuffers scene_buffers_;
  ViewBuffers view_buffers_;
  ShadeBuffers shade_buffers_;
  std::unique_ptr<CameraPasses> passes_;
  std::unique_ptr<ShadowPasses> shadows_;
  std::unique_ptr<OitPass> oit_; // CLRASTER_WITH_TRANSPARENCY off: never built (the plan rejects such scenes)
  // The camera-dependent records of the frame being rendered.
  Staged<clr_Light> lights_;
  Staged<clr_ObjectXform> xforms_;
  bool read_image_ = true; // this frame converts and reads back its image
};

} // namespace clr
