#include "passes/shadow_volume_pass.hpp"

#include <limits>

namespace clr {

constexpr std::uint32_t kVolumeTris = 8; // per scene triangle (kernels/shadow_volume.cl)

ShadowVolumePass::ShadowVolumePass(ProgramCache& cache, const FeaturePlan& plan)
    : extrude_(cache.kernel("shadow_volume.cl", {}, "volume_extrude")), setup_(cache, plan, true),
      raster_(cache, RasterMode::stencil) {}

void ShadowVolumePass::prepare(cl::Context& ctx, cl::CommandQueue& q, const std::vector<cl_int4>& adjacency,
                               const std::vector<std::uint32_t>& casters, const std::vector<std::uint32_t>& closed,
                               std::uint32_t tri_count) {
  tri_count_ = tri_count;
  stride_ = (3 * kVolumeTris * tri_count + 15) / 16 * 16;
  std::vector<cl_uint4> tris(std::size_t(kVolumeTris) * tri_count);
  for (std::size_t i = 0; i < tris.size(); ++i)
    tris[i] = {{cl_uint(3 * i), cl_uint(3 * i + 1), cl_uint(3 * i + 2), 0}};
  tris_.upload(ctx, q, tris);
  vtx_.reserve(ctx, std::size_t(CLR_VTX_CLIP_FLOATS) * stride_);
  adjacency_.upload(ctx, q, adjacency);
  casters_.upload(ctx, q, casters);
  closed_.upload(ctx, q, closed);
}

void ShadowVolumePass::enqueue(Launcher& l, ClearPass& clear, BinPass& bin, const VolumeSlotInputs& in,
                               const SceneBuffers& scene, ViewBuffers& view, clr_ViewParams params,
                               const cl::Buffer& stencil, const cl::Buffer& scene_vis, std::uint32_t pitch) {
  cl_float4 light = {{float(in.light_view.x), float(in.light_view.y), float(in.light_view.z), float(in.light_view.w)}};
  set_args(extrude_, scene.tris.buffer(), adjacency_.buffer(), casters_.buffer(), closed_.buffer(), view.vtx.buffer(),
           cl_uint(scene.vertex_stride), light, float(in.reach), params, vtx_.buffer(), cl_uint(stride_),
           cl_uint(tri_count_));
  l.launch("volume", extrude_, cl::NDRange(tri_count_), cl::NDRange(64));
  params.tri_count = kVolumeTris * tri_count_;
  // Z-fail needs every volume face however far: no far plane in this view.
  params.far = std::numeric_limits<float>::infinity();
  clear.u32(l, view.view_counters, sizeof(clr_Counters) / 4, 0);
  setup_.enqueue_triangles(l, tris_.buffer(), vtx_.buffer(), stride_, view, params);
  bin.enqueue(l, clear, view, params);
  raster_.enqueue(l, view, params, stencil, pitch, &scene_vis);
}

} // namespace clr
