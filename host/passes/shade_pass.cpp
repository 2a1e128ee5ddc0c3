#include "passes/shade_pass.hpp"

namespace clr {

ShadePass::ShadePass(ProgramCache& cache, const FeaturePlan& plan)
    : shade_(cache.kernel("shade.cl", plan.program("shade.cl").defines, "shade_samples")) {}

void ShadePass::enqueue(Launcher& l, const SceneBuffers& scene, ShadeBuffers& shade,
                        const ShadowBuffers& shadows, const clr_ViewParams& params,
                        const clr_ShadeParams& sp, const SampleGrid& grid) {
  set_args(shade_, shade.vis.buffer(), cl_uint(grid.pitch), params, sp, shadows.lights.buffer(),
           shadows.views.buffer(), shadows.maps.buffer(), shade.shade_tris.buffer(),
           scene.materials.buffer(), scene.lights.buffer(), shade.shade_colors.buffer(),
           shade.shade_positions.buffer(), shadows.planar_mask.buffer(), scene.tris.buffer(),
           shadows.object_receivers.buffer(), shadows.volume_stencil.buffer(), shade.color.buffer(),
           cl_uint(grid.count()));
  l.launch("shade", shade_, cl::NDRange(grid.pitch / 16, grid.rows), cl::NDRange(1, 8));
}

} // namespace clr
