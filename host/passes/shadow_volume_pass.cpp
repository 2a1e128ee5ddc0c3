#include "passes/shadow_volume_pass.hpp"

#include "render/capacity_policy.hpp"
#include "render/view_setup.hpp"

#include <limits>

namespace clr {

ShadowVolumePass::ShadowVolumePass(ProgramCache& cache, const FeaturePlan& plan)
    : extrude_(cache, "shadow_volume.cl", {}), setup_(cache, plan, true), raster_(cache, RasterMode::stencil) {}

void ShadowVolumePass::prepare(cl::Context& ctx, cl::CommandQueue& q, const std::vector<cl_int4>& adjacency,
                               const std::vector<std::uint32_t>& casters, const std::vector<std::uint32_t>& closed,
                               std::uint32_t tri_count) {
  tri_count_ = tri_count;
  ShadowGeometrySizes sizes = shadow_geometry_sizes(tri_count, CLR_VOLUME_TRIS);
  stride_ = sizes.vertex_stride;
  tris_.upload(ctx, q, shadow_geometry_tris(sizes.tris));
  vtx_.reserve(ctx, sizes.vtx_floats);
  adjacency_.upload(ctx, q, adjacency);
  casters_.upload(ctx, q, casters);
  closed_.upload(ctx, q, closed);
}

void ShadowVolumePass::enqueue(Launcher& l, ClearPass& clear, BinPass& bin, const VolumeSlotInputs& in,
                               const SceneBuffers& scene, ViewBuffers& view, clr_ViewParams params,
                               const cl::Buffer& stencil, const cl::Buffer& scene_vis, std::uint32_t pitch) {
  l.launch("volume",
           extrude_.bind({.tris = scene.tris,
                          .adjacency = adjacency_,
                          .caster = casters_,
                          .closed = closed_,
                          .vtx = view.vtx,
                          .stride = scene.vertex_stride,
                          .light = to_f32x4(in.light_view),
                          .reach = float(in.reach),
                          .view = params,
                          .out = vtx_,
                          .out_stride = stride_,
                          .tri_count = tri_count_}),
           cl::NDRange(tri_count_), cl::NDRange(launch::kShadowGeometryGroup));
  params.tri_count = CLR_VOLUME_TRIS * tri_count_;
  // Z-fail needs every volume face however far: no far plane in this view.
  params.far = std::numeric_limits<float>::infinity();
  clear.u32(l, view.view_counters, sizeof(clr_Counters) / 4, 0);
  setup_.enqueue_triangles(l, tris_.buffer(), vtx_.buffer(), stride_, view, params);
  bin.enqueue(l, clear, view, params);
  raster_.enqueue(l, view, params, stencil, pitch, &scene_vis);
}

void ShadowVolumePass::report_buffers(std::vector<AllocatedBuffer>& out) const {
  out.push_back(allocated(tris_));
  out.push_back(allocated(vtx_));
  out.push_back(allocated(adjacency_));
}

} // namespace clr
