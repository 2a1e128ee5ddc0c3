#include "passes/raster_pass.hpp"

#include <algorithm>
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

RasterPass::RasterPass(ProgramCache& cache, RasterMode mode) : RasterPass(cache, mode, mode_defines(mode)) {}

RasterPass::RasterPass(ProgramCache& cache, RasterMode mode, const std::vector<std::string>& defines)
    : raster_(cache, "raster.cl", defines), mode_(mode),
      alpha_mask_(std::find(defines.begin(), defines.end(), "CLR_ALPHA_MASK") != defines.end()) {}

namespace {
// The alpha test's inputs; programs without it get the target in every place.
kargs::alpha_mask_inputs mask_inputs(const SceneBuffers* scene, const ViewBuffers& view, const cl::Buffer& target) {
  if (!scene)
    return {.mask_tris = target,
            .mask_vtx = target,
            .mask_vtx_stride = 0,
            .mask_tri_material = target,
            .mask_mats = target,
            .mask_uvs = target,
            .mask_mat_maps = target,
            .mask_textures = target,
            .mask_tex_levels = target,
            .mask_tex_texels = target};
  return {.mask_tris = scene->tris,
          .mask_vtx = view.vtx,
          .mask_vtx_stride = scene->vertex_stride,
          .mask_tri_material = scene->tri_material,
          .mask_mats = scene->materials,
          .mask_uvs = scene->vtx_uvs,
          .mask_mat_maps = scene->mat_maps,
          .mask_textures = scene->textures,
          .mask_tex_levels = scene->tex_levels,
          .mask_tex_texels = scene->tex_texels};
}
} // namespace

void RasterPass::enqueue(Launcher& l, ViewBuffers& view, const clr_ViewParams& params, const cl::Buffer& target,
                         std::uint32_t pitch, const cl::Buffer* scene_vis, const cl::Buffer* tile_state,
                         const SceneBuffers* scene) {
  std::size_t tiles = std::size_t(params.tiles_x) * params.tiles_y;
  if ((mode_ == RasterMode::depth_only || mode_ == RasterMode::visibility) && !tile_state)
    throw std::logic_error("RasterPass: depth-only and visibility targets need their tile state (kernels/raster.cl)");
  if (alpha_mask_ && !scene)
    throw std::logic_error("RasterPass: the alpha test (CLR_ALPHA_MASK) needs the scene's materials and textures");
  // Modes that read no scene keys or tile state get the target in their place.
  cl::Kernel& k = raster_.bind({.setup_tris = view.setup_tris,
                                .view = params,
                                .tile_offsets = view.bin_offsets,
                                .bin_tri_ids = view.bin_tri_ids,
                                .target = target,
                                .pitch = pitch,
                                .counters = view.view_counters,
                                .scene_vis = scene_vis ? *scene_vis : target,
                                .tile_state = tile_state ? *tile_state : target,
                                .mask = mask_inputs(alpha_mask_ ? scene : nullptr, view, target)});
  // One work-item per tile (its rows in private arrays), CLR_RASTER_GROUP
  // tiles per work-group (the kernel adds the group's fragment count once).
  l.launch("raster", k, cl::NDRange(tiles), cl::NDRange(launch::kRasterGroup));
}

} // namespace clr
