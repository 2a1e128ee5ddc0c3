#include "render/buffer_sizes.hpp"

#include "render/feature_plan.hpp"

#include <algorithm>

namespace clr {

ShadowGeometrySizes shadow_geometry_sizes(std::uint32_t scene_tris, std::uint32_t per_tri) {
  ShadowGeometrySizes s;
  s.tris = per_tri * scene_tris;
  s.vertex_stride = tiles_across(3 * s.tris, CLR_VERTEX_BLOCK) * CLR_VERTEX_BLOCK;
  s.vtx_floats = std::size_t(CLR_VTX_CLIP_FLOATS) * s.vertex_stride;
  return s;
}

std::vector<cl_uint4> shadow_geometry_tris(std::uint32_t count) {
  std::vector<cl_uint4> tris(count);
  for (std::size_t i = 0; i < tris.size(); ++i)
    tris[i] = {{cl_uint(3 * i), cl_uint(3 * i + 1), cl_uint(3 * i + 2), 0}};
  return tris;
}

FrameBufferSizes frame_buffer_sizes(const FeaturePlan& plan, const GeometryLayout& layout,
                                    const FrameCapacities& caps) {
  FrameBufferSizes s;
  std::size_t tiles_x = tiles_across(plan.sample_width, CLR_TILE_W),
              tiles_y = tiles_across(plan.sample_height, 1u << plan.tile_h_log2);
  s.samples = (tiles_x * CLR_TILE_W * tiles_y) << plan.tile_h_log2;
  s.camera_tiles = tiles_x * tiles_y;
  s.max_view_tiles = s.camera_tiles;
  for (const ShadowSlot& slot : plan.shadows.slots)
    for (const ShadowFace& f : slot.faces)
      s.max_view_tiles = std::max(s.max_view_tiles, std::size_t(f.params.tiles_x) * f.params.tiles_y);
  s.vtx = std::size_t(CLR_VTX_FLOATS) * layout.vertex_stride;
  s.setup_tris = caps.raster_tris;
  s.bin_tri_ids = caps.bin_entries;
  // Colour sets for both sides, in color_parts parts of 3 components each (kernels/clr_shared.h).
  std::size_t set_floats = 2 * std::size_t(plan.color_sets) * std::size_t(plan.color_parts) * 3;
  if (plan.runs_vertex_light())
    s.vtx_colors = set_floats * layout.vertex_stride;
  if (plan.runs_face_light())
    s.tri_colors = set_floats * layout.tri_stride;
  s.vis = s.samples;
  s.color = 3 * s.samples;
  if (plan.planar_shadows)
    s.planar_mask = s.samples;
  s.volume_stencil = s.samples * std::size_t(plan.shadow_volumes);
  if (plan.transparency == Transparency::linked_list) {
    s.oit_heads = s.samples;
    s.oit_nodes = caps.oit_nodes;
  }
  if (plan.transparency == Transparency::weighted)
    s.oit_accum = CLR_WEIGHTED_CHANNELS * s.samples;
  s.output = 3 * std::size_t(plan.width) * plan.height;
  s.shadow_maps = plan.shadows.map_texels;
  return s;
}

} // namespace clr
