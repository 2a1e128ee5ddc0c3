#include "passes/setup_pass.hpp"

namespace clr {

SetupPass::SetupPass(ProgramCache& cache, const FeaturePlan& plan, bool depth_only) {
  setup_ = depth_only ? cache.kernel("setup.cl", depth_only_defines(), "setup_triangles")
                      : cache.kernel("setup.cl", plan.program("setup.cl").defines, "setup_triangles");
}

void SetupPass::enqueue_triangles(Launcher& l, const cl::Buffer& tris, const cl::Buffer& vtx, std::uint32_t stride,
                                  ViewBuffers& view, const clr_ViewParams& params) {
  set_args(setup_, tris, view.view_xforms, vtx, cl_uint(stride), params, view.setup_tris.buffer(), view.view_counters);
  // 16 triangles per work-item, CLR_SETUP_GROUP items a group (the kernel adds
  // the group's counts once; a group has at most CLR_COUNT_GROUP_MAX items).
  l.launch("setup", setup_, cl::NDRange((params.tri_count + 15) / 16), cl::NDRange(CLR_SETUP_GROUP));
}

void SetupPass::enqueue(Launcher& l, const SceneBuffers& scene, ViewBuffers& view, const clr_ViewParams& params) {
  enqueue_triangles(l, scene.tris.buffer(), view.vtx.buffer(), scene.vertex_stride, view, params);
}

} // namespace clr
