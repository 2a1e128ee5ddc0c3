#include "passes/raster_pass.hpp"

#include <stdexcept>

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
    : raster_(cache.kernel("raster.cl", mode_defines(mode), "raster_tiles")), mode_(mode) {}

void RasterPass::enqueue(Launcher& l, ViewBuffers& view, const clr_ViewParams& params, const cl::Buffer& target,
                         std::uint32_t pitch, const cl::Buffer* scene_vis, const cl::Buffer* tile_state) {
  std::size_t tiles = std::size_t(params.tiles_x) * params.tiles_y;
  if ((mode_ == RasterMode::depth_only || mode_ == RasterMode::visibility) && !tile_state)
    throw std::logic_error("RasterPass: depth-only and visibility targets need their tile state (kernels/raster.cl)");
  set_args(raster_, view.setup_tris.buffer(), params, view.bin_offsets.buffer(), view.bin_tri_ids.buffer(), target,
           cl_uint(pitch), view.view_counters, scene_vis ? *scene_vis : target, tile_state ? *tile_state : target);
  // One work-item per tile (its rows in private arrays), CLR_RASTER_GROUP
  // tiles per work-group (the kernel adds the group's fragment count once).
  l.launch("raster", raster_, cl::NDRange(tiles), cl::NDRange(CLR_RASTER_GROUP));
}

} // namespace clr
