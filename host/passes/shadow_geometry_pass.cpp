#include "passes/shadow_geometry_pass.hpp"

#include "render/view_setup.hpp"

namespace clr {

ShadowGeometryPass::ShadowGeometryPass(ProgramCache& cache, const FeaturePlan& plan, RasterMode mode,
                                       const std::string& name, std::uint32_t per_tri)
    : setup_(cache, plan, true), raster_(cache, mode), per_tri_(per_tri), tris_(name + "_tris"), vtx_(name + "_vtx") {}

void ShadowGeometryPass::prepare(cl::Context& ctx, cl::CommandQueue& q, std::uint32_t tri_count) {
  tri_count_ = tri_count;
  ShadowGeometrySizes sizes = shadow_geometry_sizes(tri_count, per_tri_);
  stride_ = sizes.vertex_stride;
  tris_.upload(ctx, q, shadow_geometry_tris(sizes.tris));
  vtx_.reserve(ctx, sizes.vtx_floats);
}

void ShadowGeometryPass::draw(Launcher& l, ClearPass& clear, BinPass& bin, ViewBuffers& view, clr_ViewParams params,
                              const cl::Buffer& target, std::uint32_t pitch, const cl::Buffer* scene_vis) {
  params.tri_count = per_tri_ * tri_count_;
  clear.u32(l, view.view_counters, sizeof(clr_Counters) / 4, 0);
  setup_.enqueue_triangles(l, tris_.buffer(), vtx_.buffer(), stride_, view, params);
  bin.enqueue(l, clear, view, params);
  raster_.enqueue(l, view, params, target, pitch, scene_vis);
}

kargs::caster_geometry ShadowGeometryPass::casters(const SceneBuffers& scene, const ViewBuffers& view,
                                                   const cl::Buffer& caster, const glm::dvec4& light_view) {
  return {.tris = scene.tris,
          .caster = caster,
          .vtx = view.vtx,
          .stride = scene.vertex_stride,
          .light = to_f32x4(light_view)};
}

void ShadowGeometryPass::report_buffers(std::vector<AllocatedBuffer>& out) const {
  out.push_back(allocated(tris_));
  out.push_back(allocated(vtx_));
}

} // namespace clr
