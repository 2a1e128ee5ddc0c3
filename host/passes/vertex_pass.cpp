#include "passes/vertex_pass.hpp"

namespace clr {

VertexPass::VertexPass(ProgramCache& cache, const FeaturePlan& plan, bool depth_only) : plan_(plan) {
  std::vector<std::string> defines = plan.program("vertex.cl").defines;
  if (depth_only) {
    transform_ = cache.kernel("vertex.cl", depth_only_defines(), "vertex_transform");
    return;
  }
  transform_ = cache.kernel("vertex.cl", defines, "vertex_transform");
  if (plan.runs_vertex_light())
    vertex_light_ = cache.kernel("vertex.cl", defines, "vertex_light");
  if (plan.runs_face_light())
    face_light_ = cache.kernel("vertex.cl", defines, "face_light");
}

void VertexPass::transform(Launcher& l, const SceneBuffers& scene, ViewBuffers& view, const clr_ViewParams& params) {
  set_args(transform_, scene.mesh_pos.buffer(), scene.mesh_nrm.buffer(), cl_uint(scene.vertex_stride),
           scene.block_object.buffer(), view.view_xforms, params, view.vtx.buffer(), cl_uint(scene.vertex_stride),
           cl_uint(scene.block_count));
  l.launch("vertex", transform_, cl::NDRange(scene.block_count), cl::NDRange(8));
}

void VertexPass::light(Launcher& l, const SceneBuffers& scene, const ViewBuffers& view, ShadeBuffers& shade,
                       const clr_ShadeParams& sp, const clr_ViewParams& params) {
  if (plan_.runs_vertex_light()) {
    set_args(vertex_light_, view.vtx.buffer(), cl_uint(scene.vertex_stride), scene.block_object.buffer(),
             view.view_xforms, scene.vertex_material.buffer(), scene.materials.buffer(), scene.lights.buffer(), sp,
             params.orthographic, shade.vtx_colors.buffer(), cl_uint(scene.block_count));
    l.launch("vertex_light", vertex_light_, cl::NDRange(scene.block_count), cl::NDRange(8));
  }
  if (plan_.runs_face_light()) {
    cl_uint blocks = scene.tri_stride / CLR_VERTEX_BLOCK;
    set_args(face_light_, view.vtx.buffer(), cl_uint(scene.vertex_stride), scene.tris.buffer(),
             scene.tri_normal.buffer(), scene.tri_material.buffer(), view.view_xforms, scene.materials.buffer(),
             scene.lights.buffer(), sp, params.orthographic, shade.tri_colors.buffer(), cl_uint(scene.tri_stride),
             cl_uint(scene.tri_count));
    l.launch("face_light", face_light_, cl::NDRange(blocks), cl::NDRange(8));
  }
}

} // namespace clr
