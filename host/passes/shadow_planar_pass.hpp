// ShadowPlanarPass (kernels/shadow_planar.cl): per planar-shadow slot, the
// casters projected onto the receiver plane from the light, rasterised into
// that slot's bit of planar_mask (one bit per sample and slot). Runs after the
// camera view's vertex stage; shade.cl applies the bit on the slot's receivers.
#pragma once

#include "passes/bin_pass.hpp"
#include "passes/clear_pass.hpp"
#include "passes/pass.hpp"
#include "passes/shadow_geometry_pass.hpp"
#include "render/buffer_sizes.hpp"

namespace clr {

struct PlanarSlotInputs {
  glm::dvec4 plane_view; // receiver plane in camera view space (unit normal, offset)
  glm::dvec4 light_view; // view-space position (w = 1) or travel direction (w = 0)
  std::uint32_t bit = 0; // 1 << (slot's planar bit)
};

class ShadowPlanarPass {
public:
  ShadowPlanarPass(ProgramCache& cache, const FeaturePlan& plan);
  // Static per scene: which objects cast onto slot k's plane (all casters but its receivers).
  void prepare(cl::Context& ctx, cl::CommandQueue& q, const std::vector<std::vector<std::uint32_t>>& casters,
               std::uint32_t tri_count);
  // One planar slot: project, set up, bin, rasterise into `mask` (the camera's sample grid).
  void enqueue(Launcher& l, ClearPass& clear, BinPass& bin, std::size_t slot_index, const PlanarSlotInputs& in,
               const SceneBuffers& scene, ViewBuffers& view, clr_ViewParams params, const cl::Buffer& mask,
               std::uint32_t pitch);
  void report_buffers(std::vector<AllocatedBuffer>& out) const;

private:
  StageKernel<kargs::planar_project> project_;
  ShadowGeometryPass geometry_;                      // CLR_PLANAR_TRIS per scene triangle
  std::vector<DeviceBuffer<std::uint32_t>> casters_; // per slot, per object: 1 = casts
};

} // namespace clr
