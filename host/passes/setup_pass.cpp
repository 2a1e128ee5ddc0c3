#include "passes/setup_pass.hpp"

#include "render/capacity_policy.hpp"

namespace clr {

SetupPass::SetupPass(ProgramCache& cache, const FeaturePlan& plan, bool depth_only)
    : setup_(cache, "setup.cl", depth_only ? depth_only_defines() : plan.program("setup.cl").defines) {}

void SetupPass::enqueue_triangles(Launcher& l, const cl::Buffer& tris, const cl::Buffer& vtx, std::uint32_t stride,
                                  ViewBuffers& view, const clr_ViewParams& params) {
  // lanes() triangles per work-item, CLR_SETUP_GROUP items a group (the
  // kernel adds the group's counts once; a group has at most
  // CLR_COUNT_GROUP_MAX items).
  l.launch("setup",
           setup_.bind({.tris = tris,
                        .xforms = view.view_xforms,
                        .vtx = vtx,
                        .stride = stride,
                        .view = params,
                        .setup_tris = view.setup_tris,
                        .counters = view.view_counters}),
           cl::NDRange(launch::items_for(params.tri_count, setup_.lanes())), cl::NDRange(launch::kSetupGroup));
}

void SetupPass::enqueue(Launcher& l, const SceneBuffers& scene, ViewBuffers& view, const clr_ViewParams& params) {
  enqueue_triangles(l, scene.tris.buffer(), view.vtx.buffer(), scene.vertex_stride, view, params);
}

} // namespace clr
