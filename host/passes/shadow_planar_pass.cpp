#include "passes/shadow_planar_pass.hpp"

namespace clr {

ShadowPlanarPass::ShadowPlanarPass(ProgramCache& cache, const FeaturePlan& plan)
    : project_(cache.kernel("shadow_planar.cl", {}, "planar_project")), setup_(cache, plan, true),
      raster_(cache, RasterMode::mask) {}

void ShadowPlanarPass::prepare(cl::Context& ctx, cl::CommandQueue& q,
                               const std::vector<std::vector<std::uint32_t>>& casters, std::uint32_t tri_count) {
  tri_count_ = tri_count;
  stride_ = (9 * tri_count + 15) / 16 * 16;
  std::vector<cl_uint4> tris(3 * std::size_t(tri_count));
  for (std::size_t i = 0; i < tris.size(); ++i)
    tris[i] = {{cl_uint(3 * i), cl_uint(3 * i + 1), cl_uint(3 * i + 2), 0}};
  tris_.upload(ctx, q, tris);
  vtx_.reserve(ctx, std::size_t(CLR_VTX_CLIP_FLOATS) * stride_);
  casters_.clear();
  for (const std::vector<std::uint32_t>& c : casters) {
    casters_.emplace_back("planar_casters");
    casters_.back().upload(ctx, q, c);
  }
}

void ShadowPlanarPass::enqueue(Launcher& l, ClearPass& clear, BinPass& bin, std::size_t slot_index,
                               const PlanarSlotInputs& in, const SceneBuffers& scene, ViewBuffers& view,
                               clr_ViewParams params, const cl::Buffer& mask, std::uint32_t pitch) {
  cl_float4 plane = {{float(in.plane_view.x), float(in.plane_view.y), float(in.plane_view.z), float(in.plane_view.w)}};
  cl_float4 light = {{float(in.light_view.x), float(in.light_view.y), float(in.light_view.z), float(in.light_view.w)}};
  set_args(project_, scene.tris.buffer(), casters_.at(slot_index).buffer(), view.vtx.buffer(),
           cl_uint(scene.vertex_stride), plane, light, params, vtx_.buffer(), cl_uint(stride_), cl_uint(tri_count_));
  l.launch("planar", project_, cl::NDRange(tri_count_), cl::NDRange(64));
  params.tri_count = 3 * tri_count_;
  params.mask_bit = in.bit;
  clear.u32(l, view.view_counters, sizeof(clr_Counters) / 4, 0);
  setup_.enqueue_triangles(l, tris_.buffer(), vtx_.buffer(), stride_, view, params);
  bin.enqueue(l, clear, view, params);
  raster_.enqueue(l, view, params, mask, pitch);
}

} // namespace clr
