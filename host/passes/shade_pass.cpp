#include "passes/shade_pass.hpp"

namespace clr {

ShadePass::ShadePass(ProgramCache& cache, const FeaturePlan& plan)
    : shade_(cache.kernel("shade.cl", plan.program("shade.cl").defines, "shade_samples")) {}

cl_uint ShadePass::bind_inputs(cl::Kernel& kernel, cl_uint first, const SceneBuffers& scene, const ViewBuffers& view,
                               const ShadeBuffers& shade, const ShadowBuffers& shadows, const clr_ShadeParams& sp,
                               const SampleGrid& grid) {
  set_args_from(kernel, first, sp, shadows.lights.buffer(), shadows.views.buffer(), shadows.maps.buffer(),
                scene.tris.buffer(), view.camera_xforms, view.vtx.buffer(), cl_uint(scene.vertex_stride),
                scene.tri_normal.buffer(), scene.tri_material.buffer(), scene.materials.buffer(), scene.lights.buffer(),
                shade.vtx_colors.buffer(), shade.tri_colors.buffer(), cl_uint(scene.tri_stride),
                shadows.planar_mask.buffer(), shadows.object_receivers.buffer(), shadows.volume_stencil.buffer(),
                cl_uint(grid.count()));
  return first + 19;
}

void ShadePass::enqueue(Launcher& l, const SceneBuffers& scene, const ViewBuffers& view, ShadeBuffers& shade,
                        const ShadowBuffers& shadows, const clr_ViewParams& params, const clr_ShadeParams& sp,
                        const SampleGrid& grid) {
  set_args(shade_, shade.vis.buffer(), cl_uint(grid.pitch), params);
  cl_uint next = bind_inputs(shade_, 3, scene, view, shade, shadows, sp, grid);
  set_args_from(shade_, next, shade.color.buffer());
  // A work-group is 8 neighbouring 16-sample blocks of one row (128 samples,
  // 1 KiB of visibility keys in one stream): 12 % faster shading than 8 rows of
  // one block (bunny-phong 8.8-9.4 -> 7.7-8.1 ms, alternating runs).
  l.launch("shade", shade_, cl::NDRange(grid.pitch / 16, grid.rows), cl::NDRange(8, 1));
}

} // namespace clr
