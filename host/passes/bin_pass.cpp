#include "passes/bin_pass.hpp"

#include "render/capacity_policy.hpp"

namespace clr {

BinPass::BinPass(ProgramCache& cache)
    : count_(cache, "bin.cl", {}), offsets_(cache, "bin.cl", {}), scatter_(cache, "bin.cl", {}) {}

void BinPass::enqueue(Launcher& l, ClearPass& clear, ViewBuffers& view, const clr_ViewParams& params) {
  if (!view.bin_counts_zero) { // a new allocation; afterwards bin_scatter leaves the counters at 0
    clear.u32(l, view.bin_counts.buffer(), view.bin_counts.capacity(), 0);
    view.bin_counts_zero = true;
  }
  // The raster triangle count is only known on the device: launch over the
  // capacity, kernels stop at the counter.
  cl::NDRange items(launch::items_for(params.raster_capacity, CLR_BIN_COUNT_TRIS)), group(launch::kBinGroup);
  l.launch("bin",
           count_.bind({.setup_tris = view.setup_tris,
                        .view = params,
                        .tile_counts = view.bin_counts,
                        .counters = view.view_counters}),
           items, group);
  l.launch("bin",
           offsets_.bind({.view = params,
                          .tile_counts = view.bin_counts,
                          .tile_offsets = view.bin_offsets,
                          .counters = view.view_counters}),
           cl::NDRange(1), cl::NDRange(1));
  l.launch("bin",
           scatter_.bind({.setup_tris = view.setup_tris,
                          .view = params,
                          .tile_fill = view.bin_counts,
                          .tile_offsets = view.bin_offsets,
                          .bin_tri_ids = view.bin_tri_ids,
                          .counters = view.view_counters}),
           items, group);
}

} // namespace clr
