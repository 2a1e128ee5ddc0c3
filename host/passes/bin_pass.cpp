#include "passes/bin_pass.hpp"

#include "render/capacity_policy.hpp"

#include <string>
#include <vector>

namespace clr {

// Work-items of bin_count_wide and bin_scatter_wide: 64 wide triangles' parts
// at once, 16 work-groups of launch::kBinGroup (both threads get some).
constexpr std::size_t kWideItems = 64 * CLR_BIN_WIDE_SPLIT;

namespace {

std::vector<std::string> bin_defines(int wide_tiles) {
  if (wide_tiles <= 0)
    return {};
  return {"CLR_BIN_WIDE_TILES=" + std::to_string(wide_tiles)};
}

// bin_count and bin_count_wide take the same arguments; so do bin_scatter and
// bin_scatter_wide.
template <class Args> Args count_args(ViewBuffers& view, const clr_ViewParams& params) {
  return {.setup_tris = view.setup_tris,
          .view = params,
          .tile_counts = view.bin_counts,
          .bin_wide_ids = view.bin_wide_ids,
          .counters = view.view_counters};
}

template <class Args> Args scatter_args(ViewBuffers& view, const clr_ViewParams& params) {
  return {.setup_tris = view.setup_tris,
          .view = params,
          .tile_fill = view.bin_counts,
          .tile_offsets = view.bin_offsets,
          .bin_tri_ids = view.bin_tri_ids,
          .bin_wide_ids = view.bin_wide_ids,
          .counters = view.view_counters};
}

} // namespace

BinPass::BinPass(ProgramCache& cache, int wide_tiles)
    : count_(cache, "bin.cl", bin_defines(wide_tiles)), offsets_(cache, "bin.cl", bin_defines(wide_tiles)),
      scatter_(cache, "bin.cl", bin_defines(wide_tiles)), count_wide_(cache, "bin.cl", bin_defines(wide_tiles)),
      scatter_wide_(cache, "bin.cl", bin_defines(wide_tiles)) {}

void BinPass::enqueue(Launcher& l, ClearPass& clear, ViewBuffers& view, const clr_ViewParams& params) {
  if (!view.bin_counts_zero) { // a new allocation; afterwards bin_scatter leaves the counters at 0
    clear.u32(l, view.bin_counts.buffer(), view.bin_counts.capacity(), 0);
    view.bin_counts_zero = true;
  }
  // The raster triangle count is only known on the device: launch over the
  // capacity, kernels stop at the counter. The wide triangles' parts: their
  // number too, so a fixed launch (parts beyond it loop).
  cl::NDRange items(launch::items_for(params.raster_capacity, CLR_BIN_COUNT_TRIS)), group(launch::kBinGroup);
  cl::NDRange wide_items(kWideItems);
  l.launch("bin", count_.bind(count_args<kargs::bin_count>(view, params)), items, group);
  l.launch("bin", count_wide_.bind(count_args<kargs::bin_count_wide>(view, params)), wide_items, group);
  l.launch("bin",
           offsets_.bind({.view = params,
                          .tile_counts = view.bin_counts,
                          .tile_offsets = view.bin_offsets,
                          .counters = view.view_counters}),
           cl::NDRange(1), cl::NDRange(1));
  l.launch("bin", scatter_.bind(scatter_args<kargs::bin_scatter>(view, params)), items, group);
  l.launch("bin", scatter_wide_.bind(scatter_args<kargs::bin_scatter_wide>(view, params)), wide_items, group);
}

} // namespace clr
