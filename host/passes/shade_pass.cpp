#include "passes/shade_pass.hpp"

#include "render/capacity_policy.hpp"

namespace clr {

kargs::shade_inputs shade_inputs(const SceneBuffers& scene, const ViewBuffers& view, const ShadeBuffers& shade,
                                 const ShadowBuffers& shadows, const clr_ShadeParams& sp, const SampleGrid& grid) {
  return {.sp = sp,
          .shadow_lights = shadows.lights,
          .shadow_views = shadows.views,
          .shadow_maps = shadows.maps,
          .tris = scene.tris,
          .xforms = view.camera_xforms,
          .vtx = view.vtx,
          .vtx_stride = scene.vertex_stride,
          .tri_normal = scene.tri_normal,
          .tri_material = scene.tri_material,
          .mats = scene.materials,
          .lights = scene.lights,
          .vtx_colors = shade.vtx_colors,
          .tri_colors = shade.tri_colors,
          .tri_stride = scene.tri_stride,
          .planar_mask = shadows.planar_mask,
          .object_receivers = shadows.object_receivers,
          .volume_stencil = shadows.volume_stencil,
          .plane_stride = cl_uint(grid.count()),
          .vtx_uvs = scene.vtx_uvs,
          .mat_maps = scene.mat_maps,
          .textures = scene.textures,
          .tex_levels = scene.tex_levels,
          .tex_texels = scene.tex_texels};
}

ShadePass::ShadePass(ProgramCache& cache, const FeaturePlan& plan)
    : shade_(cache, "shade.cl", plan.program("shade.cl").defines) {}

void ShadePass::enqueue(Launcher& l, const SceneBuffers& scene, const ViewBuffers& view, ShadeBuffers& shade,
                        const ShadowBuffers& shadows, const clr_ViewParams& params, const clr_ShadeParams& sp,
                        const SampleGrid& grid) {
  cl::Kernel& k = shade_.bind({.vis = shade.vis,
                               .pitch = grid.pitch,
                               .view = params,
                               .inputs = shade_inputs(scene, view, shade, shadows, sp, grid),
                               .color = shade.color});
  l.launch("shade", k, cl::NDRange(grid.pitch / shade_.lanes(), grid.rows), cl::NDRange(launch::kShadeGroupX, 1));
}

} // namespace clr
