// ShadePass (kernels/shade.cl): colour per sample from the visibility buffer.
#pragma once

#include "passes/pass.hpp"

namespace clr {

// The shading inputs (the shade_inputs group of kernels/clr_kernel_args.h)
// of the camera view: every kernel that shades takes them.
kargs::shade_inputs shade_inputs(const SceneBuffers& scene, const ViewBuffers& view, const ShadeBuffers& shade,
                                 const ShadowBuffers& shadows, const clr_ShadeParams& sp, const SampleGrid& grid);

class ShadePass {
public:
  ShadePass(ProgramCache& cache, const FeaturePlan& plan);
  void enqueue(Launcher& l, const SceneBuffers& scene, const ViewBuffers& view, ShadeBuffers& shade,
               const ShadowBuffers& shadows, const clr_ViewParams& params, const clr_ShadeParams& sp,
               const SampleGrid& grid);

private:
  StageKernel<kargs::shade_samples> shade_;
};

} // namespace clr
