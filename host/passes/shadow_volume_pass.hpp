// ShadowVolumePass (kernels/shadow_volume.cl): per volume-shadow slot, the
// casters' volumes (caps and silhouette quads) extruded on the device and
// counted per sample into that slot's stencil plane by the z-fail raster.
// Runs after the camera view is rasterised (it needs the visibility buffer).
#pragma once

#include "passes/bin_pass.hpp"
#include "passes/clear_pass.hpp"
#include "passes/pass.hpp"
#include "passes/shadow_geometry_pass.hpp"
#include "render/buffer_sizes.hpp"

namespace clr {

struct VolumeSlotInputs {
  glm::dvec4 light_view;     // view-space position (w = 1) or travel direction (w = 0)
  double reach = 1;          // extrusion distance beyond every receiver (world units)
  glm::dvec4 far_plane{0.0}; // view space: the plane the far points lie on instead (0: none; ShadowSlot)
};

class ShadowVolumePass {
public:
  ShadowVolumePass(ProgramCache& cache, const FeaturePlan& plan);
  // `closed`: per object, 1 when its mesh is closed (classic one-sided volume).
  void prepare(cl::Context& ctx, cl::CommandQueue& q, const std::vector<cl_int4>& adjacency,
               const std::vector<std::uint32_t>& casters, const std::vector<std::uint32_t>& closed,
               std::uint32_t tri_count);
  void enqueue(Launcher& l, ClearPass& clear, BinPass& bin, const VolumeSlotInputs& in, const SceneBuffers& scene,
               ViewBuffers& view, clr_ViewParams params, const cl::Buffer& stencil, const cl::Buffer& scene_vis,
               std::uint32_t pitch);
  void report_buffers(std::vector<AllocatedBuffer>& out) const;

private:
  StageKernel<kargs::volume_extrude> extrude_;
  ShadowGeometryPass geometry_; // CLR_VOLUME_TRIS per scene triangle
  DeviceBuffer<cl_int4> adjacency_{"volume_adjacency"};
  DeviceBuffer<std::uint32_t> casters_{"volume_casters"};
  DeviceBuffer<std::uint32_t> closed_{"volume_closed"};
};

} // namespace clr
