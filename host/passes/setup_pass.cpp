#include "passes/setup_pass.hpp"

namespace clr {

SetupPass::SetupPass(ProgramCache& cache, const FeaturePlan& plan, bool depth_only) {
  setup_ = depth_only ? cache.kernel("setup.cl", {"CLR_DEPTH_ONLY"}, "setup_triangles")
                      : cache.kernel("setup.cl", plan.program("setup.cl").defines, "setup_triangles");
}

const cl::Buffer& SetupPass::unused(Launcher& l) {
  if (!unused_.buffer()()) {
    cl::Context ctx = l.queue().getInfo<CL_QUEUE_CONTEXT>();
    unused_.reserve(ctx, 16);
  }
  return unused_.buffer();
}

void SetupPass::enqueue_triangles(Launcher& l, const cl::Buffer& tris, const cl::Buffer& vtx,
                                  std::uint32_t stride, ViewBuffers& view,
                                  const clr_ViewParams& params) {
  const cl::Buffer& none = unused(l);
  set_args(setup_, tris, none, view.view_xforms, vtx, cl_uint(stride), params,
           view.setup_tris.buffer(), none, none, none, cl_uint(0), none, none, none, view.view_counters);
  l.launch("setup", setup_, cl::NDRange((params.tri_count + 15) / 16), cl::NDRange(8));
}

void SetupPass::enqueue(Launcher& l, const SceneBuffers& scene, ViewBuffers& view,
                        ShadeBuffers* shade, const clr_ViewParams& params) {
  const cl::Buffer& none = unused(l);
  set_args(setup_, scene.tris.buffer(), scene.tri_material.buffer(), view.view_xforms,
           view.vtx.buffer(), cl_uint(scene.vertex_stride), params, view.setup_tris.buffer(),
           shade ? shade->shade_tris.buffer() : none, shade ? shade->vtx_colors.buffer() : none,
           shade ? shade->tri_colors.buffer() : none, cl_uint(scene.tri_stride),
           shade ? shade->shade_colors.buffer() : none, shade ? shade->shade_positions.buffer() : none,
           scene.tri_normal.buffer(), view.view_counters);
  l.launch("setup", setup_, cl::NDRange((scene.tri_count + 15) / 16), cl::NDRange(8)); // 16 per work-item
}

} // namespace clr
