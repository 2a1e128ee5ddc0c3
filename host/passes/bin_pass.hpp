// BinPass (kernels/bin.cl): count, prefix-sum, scatter raster triangles into
// tiles; the wide triangles' walks shared out by bin_count_wide and
// bin_scatter_wide.
#pragma once

#include "passes/clear_pass.hpp"
#include "passes/pass.hpp"

namespace clr {

class BinPass {
public:
  // `wide_tiles`: CLR_BIN_WIDE_TILES, the tile box from which a triangle's
  // walk is shared out (0: bin.cl's default; tests set it low).
  explicit BinPass(ProgramCache& cache, int wide_tiles = 0);
  void enqueue(Launcher& l, ClearPass& clear, ViewBuffers& view, const clr_ViewParams& params);

private:
  StageKernel<kargs::bin_count> count_;
  StageKernel<kargs::bin_offsets> offsets_;
  StageKernel<kargs::bin_scatter> scatter_;
  StageKernel<kargs::bin_count_wide> count_wide_;
  StageKernel<kargs::bin_scatter_wide> scatter_wide_;
};

} // namespace clr
