#include "passes/bin_pass.hpp"

namespace clr {

BinPass::BinPass(ProgramCache& cache)
    : count_(cache.kernel("bin.cl", {}, "bin_count")), offsets_(cache.kernel("bin.cl", {}, "bin_offsets")),
      scatter_(cache.kernel("bin.cl", {}, "bin_scatter")) {}

void BinPass::enqueue(Launcher& l, ClearPass& clear, ViewBuffers& view, const clr_ViewParams& params) {
  if (!view.bin_counts_zero) { // a new allocation; afterwards bin_scatter leaves the counters at 0
    clear.u32(l, view.bin_counts.buffer(), view.bin_counts.capacity(), 0);
    view.bin_counts_zero = true;
  }
  // The raster triangle count is only known on the device: launch over the
  // capacity, kernels stop at the counter.
  set_args(count_, view.setup_tris.buffer(), params, view.bin_counts.buffer(), view.view_counters);
  l.launch("bin", count_, cl::NDRange((params.raster_capacity + CLR_BIN_COUNT_TRIS - 1) / CLR_BIN_COUNT_TRIS),
           cl::NDRange(64));
  set_args(offsets_, params, view.bin_counts.buffer(), view.bin_offsets.buffer(), view.view_counters);
  l.launch("bin", offsets_, cl::NDRange(1), cl::NDRange(1));
  set_args(scatter_, view.setup_tris.buffer(), params, view.bin_counts.buffer(), view.bin_offsets.buffer(),
           view.bin_tri_ids.buffer(), view.view_counters);
  l.launch("bin", scatter_, cl::NDRange((params.raster_capacity + CLR_BIN_COUNT_TRIS - 1) / CLR_BIN_COUNT_TRIS),
           cl::NDRange(64));
}

} // namespace clr
