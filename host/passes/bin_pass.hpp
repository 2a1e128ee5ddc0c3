// BinPass (kernels/bin.cl): count, prefix-sum, scatter raster triangles into tiles.
#pragma once

#include "passes/clear_pass.hpp"
#include "passes/pass.hpp"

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
