#include "passes/shadow_planar_pass.hpp"

#include "render/capacity_policy.hpp"
#include "render/view_setup.hpp"

namespace clr {

ShadowPlanarPass::ShadowPlanarPass(ProgramCache& cache, const FeaturePlan& plan)
    : project_(cache, "shadow_planar.cl", {}), setup_(cache, plan, true), raster_(cache, RasterMode::mask) {}

void ShadowPlanarPass::prepare(cl::Context& ctx, cl::CommandQueue& q,
                               const std::vector<std::vector<std::uint32_t>>& casters, std::uint32_t tri_count) {
  tri_count_ = tri_count;
  ShadowGeometrySizes sizes = shadow_geometry_sizes(tri_count, CLR_PLANAR_TRIS);
  stride_ = sizes.vertex_stride;
  tris_.upload(ctx, q, shadow_geometry_tris(sizes.tris));
  vtx_.reserve(ctx, sizes.vtx_floats);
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
           project_.bind({.tris = scene.tris,
                          .caster = casters_.at(slot_index),
                          .vtx = view.vtx,
                          .stride = scene.vertex_stride,
                          .plane = to_f32x4(in.plane_view),
                          .light = to_f32x4(in.light_view),
                          .view = params,
                          .out = vtx_,
                          .out_stride = stride_,
                          .tri_count = tri_count_}),
           cl::NDRange(tri_count_), cl::NDRange(launch::kShadowGeometryGroup));
  params.tri_count = CLR_PLANAR_TRIS * tri_count_;
  params.mask_bit = in.bit;
  clear.u32(l, view.view_counters, sizeof(clr_Counters) / 4, 0);
  setup_.enqueue_triangles(l, tris_.buffer(), vtx_.buffer(), stride_, view, params);
  bin.enqueue(l, clear, view, params);
  raster_.enqueue(l, view, params, mask, pitch);
}

void ShadowPlanarPass::report_buffers(std::vector<AllocatedBuffer>& out) const {
  out.push_back(allocated(tris_));
  out.push_back(allocated(vtx_));
}

} // namespace clr
