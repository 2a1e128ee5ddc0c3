// ShadePass (kernels/shade.cl): colour per sample from the visibility buffer.
#pragma once

#include "cl/launcher.hpp"
#include "cl/program_cache.hpp"
#include "render/feature_plan.hpp"
#include "render/frame_buffers.hpp"

namespace clr {

class ShadePass {
public:
  ShadePass(ProgramCache& cache, const FeaturePlan& plan);
  void enqueue(Launcher& l, const SceneBuffers& scene, const ViewBuffers& view, ShadeBuffers& shade,
               const ShadowBuffers& shadows, const clr_ViewParams& params, const clr_ShadeParams& sp,
               const SampleGrid& grid);
  // Sets CLR_SHADE_PARAMS (lib/shade_sample.clh) of any shading kernel, from argument `first`;
  // returns the index after them.
  static cl_uint bind_inputs(cl::Kernel& kernel, cl_uint first, const SceneBuffers& scene, const ViewBuffers& view,
                             const ShadeBuffers& shade, const ShadowBuffers& shadows, const clr_ShadeParams& sp,
                             const SampleGrid& grid);

private:
  cl::Kernel shade_;
};

} // namespace clr
