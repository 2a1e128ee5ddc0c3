// SetupPass (kernels/setup.cl): cull, clip, snap and emit raster triangles.
#pragma once

#include "passes/pass.hpp"

namespace clr {

class SetupPass {
public:
  SetupPass(ProgramCache& cache, const FeaturePlan& plan, bool depth_only);
  void enqueue(Launcher& l, const SceneBuffers& scene, ViewBuffers& view, const clr_ViewParams& params);
  // Depth-only setup of triangles that are not the scene's (planar shadow
  // projections, shadow volumes): `tris` index `vtx` (CLR_VTX_CLIP_COMPONENTS
  // arrays of `stride`), params.tri_count of them, object 0 of the view's xforms.
  void enqueue_triangles(Launcher& l, const cl::Buffer& tris, const cl::Buffer& vtx, std::uint32_t stride,
                         ViewBuffers& view, const clr_ViewParams& params);

private:
  StageKernel<kargs::setup_triangles> setup_;
};

} // namespace clr
