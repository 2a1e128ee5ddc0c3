// RasterPass (kernels/raster.cl): one work-group per tile, nearest key per
// sample into the target (64-bit depth|id keys, or 32-bit depth for
// depth-only views, or coverage counts for tests).
#pragma once

#include "passes/pass.hpp"

namespace clr {

enum class RasterMode { visibility, depth_only, coverage_count, mask, stencil };

class RasterPass {
public:
  RasterPass(ProgramCache& cache, RasterMode mode);
  // The program as the feature plan lists it (its defines include the mode's,
  // and CLR_ALPHA_MASK where cut-outs are drawn).
  RasterPass(ProgramCache& cache, RasterMode mode, const std::vector<std::string>& defines);
  // `scene_vis`: the camera's visibility buffer (stencil mode only);
  // `tile_state`: a word per tile of the target (depth-only and visibility
  // modes: kernels/raster.cl keeps it; 1 where the target's content is unknown);
  // `scene`: the materials and textures of the alpha test (CLR_ALPHA_MASK only).
  void enqueue(Launcher& l, ViewBuffers& view, const clr_ViewParams& params, const cl::Buffer& target,
               std::uint32_t pitch, const cl::Buffer* scene_vis = nullptr, const cl::Buffer* tile_state = nullptr,
               const SceneBuffers* scene = nullptr);

private:
  StageKernel<kargs::raster_tiles> raster_;
  RasterMode mode_;
  bool alpha_mask_ = false;
};

} // namespace clr
