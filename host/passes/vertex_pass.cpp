#include "passes/vertex_pass.hpp"

#include "render/capacity_policy.hpp"

namespace clr {

VertexPass::VertexPass(ProgramCache& cache, const FeaturePlan& plan, bool depth_only) : plan_(plan) {
  if (depth_only) {
    transform_ = {cache, "vertex.cl", depth_only_defines()};
    return;
  }
  const std::vector<std::string>& defines = plan.program("vertex.cl").defines;
  transform_ = {cache, "vertex.cl", defines};
  if (plan.runs_vertex_light())
    vertex_light_ = {cache, "vertex.cl", defines};
  if (plan.runs_face_light())
    face_light_ = {cache, "vertex.cl", defines};
}

void VertexPass::transform(Launcher& l, const SceneBuffers& scene, ViewBuffers& view, const clr_ViewParams& params) {
  l.launch("vertex",
           transform_.bind({.mesh_pos = scene.mesh_pos,
                            .mesh_nrm = scene.mesh_nrm,
                            .mesh_stride = scene.vertex_stride,
                            .block_object = scene.block_object,
                            .xforms = view.view_xforms,
                            .view = params,
                            .vtx = view.vtx,
                            .vtx_stride = scene.vertex_stride,
                            .block_count = scene.block_count}),
           cl::NDRange(scene.block_count * (CLR_BLOCK / transform_.lanes())), cl::NDRange(launch::kVertexGroup));
}

void VertexPass::light(Launcher& l, const SceneBuffers& scene, const ViewBuffers& view, ShadeBuffers& shade,
                       const clr_ShadeParams& sp, const clr_ViewParams& params) {
  kargs::view_lighting lighting{.vtx = view.vtx,
                                .stride = scene.vertex_stride,
                                .xforms = view.view_xforms,
                                .mats = scene.materials,
                                .lights = scene.lights,
                                .sp = sp,
                                .orthographic = params.orthographic};
  if (plan_.runs_vertex_light())
    l.launch("vertex_light",
             vertex_light_.bind({.lighting = lighting,
                                 .block_object = scene.block_object,
                                 .vertex_material = scene.vertex_material,
                                 .vtx_colors = shade.vtx_colors,
                                 .block_count = scene.block_count}),
             cl::NDRange(scene.block_count * (CLR_BLOCK / vertex_light_.lanes())), cl::NDRange(launch::kVertexGroup));
  if (plan_.runs_face_light())
    l.launch("face_light",
             face_light_.bind({.lighting = lighting,
                               .tris = scene.tris,
                               .tri_normal = scene.tri_normal,
                               .tri_material = scene.tri_material,
                               .tri_colors = shade.tri_colors,
                               .tri_stride = scene.tri_stride,
                               .tri_count = scene.tri_count}),
             cl::NDRange(scene.tri_stride / face_light_.lanes()), cl::NDRange(launch::kVertexGroup));
}

} // namespace clr
