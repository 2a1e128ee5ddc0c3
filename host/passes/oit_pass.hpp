// OitPass (kernels/oit_insert.cl, kernels/resolve.cl): transparency by
// per-pixel linked lists. insert: the transparent triangles' fragments in
// front of the opaque surface, shaded, into the node pool; resolve: per
// sample, the max_layers nearest sorted and blended over the opaque colour.
#pragma once

#include "cl/launcher.hpp"
#include "cl/program_cache.hpp"
#include "render/feature_plan.hpp"
#include "render/frame_buffers.hpp"

namespace clr {

class OitPass {
public:
  OitPass(ProgramCache& cache, const FeaturePlan& plan);
  void insert(Launcher& l, const SceneBuffers& scene, ShadeBuffers& shade, const ShadowBuffers& shadows,
              ViewBuffers& view, const clr_ViewParams& params, const clr_ShadeParams& sp,
              const SampleGrid& grid, std::uint32_t node_capacity);
  void resolve(Launcher& l, ShadeBuffers& shade, const SampleGrid& grid, std::uint32_t node_capacity);

private:
  cl::Kernel insert_, resolve_;
};

} // namespace clr
