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
  // `scene_vis`: the camera's visibility buffer (stencil mode only);
  // `tile_state`: a word per tile of the target (depth-only and visibility
  // modes: kernels/raster.cl keeps it; 1 where the target's content is unknown).
  void enqueue(Launcher& l, ViewBuffers& view, const clr_ViewParams& params, const cl::Buffer& target,
               std::uint32_t pitch, const cl::Buffer* scene_vis = nullptr, const cl::Buffer* tile_state = nullptr);

private:
  StageKernel<kargs::raster_tiles> raster_;
  RasterMode mode_;
};

} // namespace clr
