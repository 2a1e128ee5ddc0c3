#include "passes/shadow_volume_pass.hpp"

#include "render/capacity_policy.hpp"
#include "render/view_setup.hpp"

#include <limits>

namespace clr {

ShadowVolumePass::ShadowVolumePass(ProgramCache& cache, const FeaturePlan& plan)
    : extrude_(cache, "shadow_volume.cl", {}), geometry_(cache, plan, RasterMode::stencil, "volume", CLR_VOLUME_TRIS) {}

void ShadowVolumePass::prepare(cl::Context& ctx, cl::CommandQueue& q, const std::vector<cl_int4>& adjacency,
                               const std::vector<std::uint32_t>& casters, const std::vector<std::uint32_t>& closed,
                               std::uint32_t tri_count) {
  geometry_.prepare(ctx, q, tri_count);
  adjacency_.upload(ctx, q, adjacency);
  casters_.upload(ctx, q, casters);
  closed_.upload(ctx, q, closed);
}

void ShadowVolumePass::enqueue(Launcher& l, ClearPass& clear, BinPass& bin, const VolumeSlotInputs& in,
                               const SceneBuffers& scene, ViewBuffers& view, clr_ViewParams params,
                               const cl::Buffer& stencil, const cl::Buffer& scene_vis, std::uint32_t pitch) {
  l.launch("volume",
           extrude_.bind({.casters = geometry_.casters(scene, view, casters_.buffer(), in.light_view),
                          .adjacency = adjacency_,
                          .closed = closed_,
                          .reach = float(in.reach),
                          .far_plane = to_f32x4(in.far_plane),
                          .generated = geometry_.outputs(params)}),
           cl::NDRange(geometry_.scene_tris()), cl::NDRange(launch::kShadowGeometryGroup));
  // Z-fail needs every volume face however far: no far plane in this view.
  params.far = std::numeric_limits<float>::infinity();
  geometry_.draw(l, clear, bin, view, params, stencil, pitch, &scene_vis);
}

void ShadowVolumePass::report_buffers(std::vector<AllocatedBuffer>& out) const {
  geometry_.report_buffers(out);
  out.push_back(allocated(adjacency_));
}

} // namespace clr
