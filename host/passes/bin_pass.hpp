// BinPass (kernels/bin.cl): count, prefix-sum, scatter raster triangles into tiles.
#pragma once

#include "cl/kernel_args.hpp"
#include "cl/launcher.hpp"
#include "cl/program_cache.hpp"
#include "passes/clear_pass.hpp"
#include "render/frame_buffers.hpp"

namespace clr {

class BinPass {
public:
  explicit BinPass(ProgramCache& cache);
  void enqueue(Launcher& l, ClearPass& clear, ViewBuffers& view, const clr_ViewParams& params);

private:
  StageKernel<kargs::bin_count> count_;
  StageKernel<kargs::bin_offsets> offsets_;
  StageKernel<kargs::bin_scatter> scatter_;
};

} // namespace clr
