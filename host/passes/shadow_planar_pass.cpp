#include "passes/shadow_planar_pass.hpp"

#include "render/capacity_policy.hpp"
#include "render/view_setup.hpp"

namespace clr {

ShadowPlanarPass::ShadowPlanarPass(ProgramCache& cache, const FeaturePlan& plan)
    : project_(cache, "shadow_planar.cl", {}), geometry_(cache, plan, RasterMode::mask, "planar", CLR_PLANAR_TRIS) {}

void ShadowPlanarPass::prepare(cl::Context& ctx, cl::CommandQueue& q,
                               const std::vector<std::vector<std::uint32_t>>& casters, std::uint32_t tri_count) {
  geometry_.prepare(ctx, q, tri_count);
  casters_.clear();
  for (const std::vector<std::uint32_t>& c : casters) {
    casters_.emplace_back("planar_casters");
    casters_.back().upload(ctx, q, c);
  }
}

void ShadowPlanarPass::enqueue(Launcher& l, ClearPass& clear, BinPass& bin, std::size_t slot_index,
                               const PlanarSlotInputs& in, const SceneBuffers& scene, ViewBuffers& view,
                               clr_ViewParams params, const cl::Buffer& mask, std::uint32_t pitch) {
  l.launch("planar",
           project_.bind({.casters = geometry_.casters(scene, view, casters_.at(slot_index).buffer(), in.light_view),
                          .plane = to_f32x4(in.plane_view),
                          .generated = geometry_.outputs(params)}),
           cl::NDRange(geometry_.scene_tris()), cl::NDRange(launch::kShadowGeometryGroup));
  params.mask_bit = in.bit;
  geometry_.draw(l, clear, bin, view, params, mask, pitch);
}

void ShadowPlanarPass::report_buffers(std::vector<AllocatedBuffer>& out) const {
  geometry_.report_buffers(out);
}

} // namespace clr
