#include "passes/raster_pass.hpp"

#include <stdexcept>

#include "render/capacity_policy.hpp"
#include "render/feature_plan.hpp"

namespace clr {
namespace {
std::vector<std::string> mode_defines(RasterMode mode) {
  switch (mode) {
  case RasterMode::depth_only:
    return depth_only_defines();
  case RasterMode::coverage_count:
    return {"CLR_RASTER_COUNT"};
  case RasterMode::mask:
    return {"CLR_RASTER_MASK"};
  case RasterMode::stencil:
    return {"CLR_RASTER_STENCIL"};
  default:
    return {};
  }
}
} // namespace

RasterPass::RasterPass(ProgramCache& cache, RasterMode mode)
    : raster_(cache, "raster.cl", mode_defines(mode)), mode_(mode) {}

void RasterPass::enqueue(Launcher& l, ViewBuffers& view, const clr_ViewParams& params, const cl::Buffer& target,
                         std::uint32_t pitch, const cl::Buffer* scene_vis, const cl::Buffer* tile_state) {
  std::size_t tiles = std::size_t(params.tiles_x) * params.tiles_y;
  if ((mode_ == RasterMode::depth_only || mode_ == RasterMode::visibility) && !tile_state)
    throw std::logic_error("RasterPass: depth-only and visibility targets need their tile state (kernels/raster.cl)");
  // Modes that read no scene keys or tile state get the target in their place.
  cl::Kernel& k = raster_.bind({.setup_tris = view.setup_tris,
                                .view = params,
                                .tile_offsets = view.bin_offsets,
                                .bin_tri_ids = view.bin_tri_ids,
                                .target = target,
                                .pitch = pitch,
                                .counters = view.view_counters,
                                .scene_vis = scene_vis ? *scene_vis : target,
                                .tile_state = tile_state ? *tile_state : target});
  // One work-item per tile (its rows in private arrays), CLR_RASTER_GROUP
  // tiles per work-group (the kernel adds the group's fragment count once).
  l.launch("raster", k, cl::NDRange(tiles), cl::NDRange(launch::kRasterGroup));
}

} // namespace clr
