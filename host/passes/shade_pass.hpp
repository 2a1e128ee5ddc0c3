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
  void enqueue(Launcher& l, const SceneBuffers& scene, ShadeBuffers& shade,
               const ShadowBuffers& shadows, const clr_ViewParams& params,
               const clr_ShadeParams& sp, const SampleGrid& grid);

private:
  cl::Kernel shade_;
};

} // namespace clr
