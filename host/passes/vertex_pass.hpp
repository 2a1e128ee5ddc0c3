// VertexPass (kernels/vertex.cl): vertex_transform for a view; vertex_light
// (Gouraud) and face_light (flat) for the camera view when the plan has them.
#pragma once

#include "passes/pass.hpp"

namespace clr {

class VertexPass {
public:
  VertexPass(ProgramCache& cache, const FeaturePlan& plan, bool depth_only);
  void transform(Launcher& l, const SceneBuffers& scene, ViewBuffers& view, const clr_ViewParams& params);
  void light(Launcher& l, const SceneBuffers& scene, const ViewBuffers& view, ShadeBuffers& shade,
             const clr_ShadeParams& sp, const clr_ViewParams& params);

private:
  const FeaturePlan& plan_;
  StageKernel<kargs::vertex_transform> transform_;
  StageKernel<kargs::vertex_light> vertex_light_;
  StageKernel<kargs::face_light> face_light_;
};

} // namespace clr
