#include "render/frame_buffers.hpp"

#include "render/scene_geometry.hpp"
#include "render/texture_upload.hpp"

#include <cstring>

namespace clr {
namespace {

template <class T> void report_if_allocated(std::vector<AllocatedBuffer>& out, const DeviceBuffer<T>& b) {
  if (b.capacity())
    out.push_back(allocated(b));
}

template <class... T> void report_all(std::vector<AllocatedBuffer>& out, const DeviceBuffer<T>&... b) {
  (report_if_allocated(out, b), ...);
}

} // namespace

void upload_scene_buffers(cl::Context& ctx, cl::CommandQueue& q, const SceneGeometry& g, SceneBuffers& b) {
  b.vertex_stride = g.vertex_stride;
  b.block_count = g.vertex_stride / CLR_VERTEX_BLOCK;
  b.tri_count = std::uint32_t(g.tris.size());
  b.tri_stride = g.tri_stride;
  b.mesh_pos.upload(ctx, q, g.positions);
  b.mesh_nrm.upload(ctx, q, g.normals);
  b.block_object.upload(ctx, q, g.block_object);
  b.vertex_material.upload(ctx, q, g.vertex_material);
  std::vector<cl_uint4> tris(g.tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (int k = 0; k < 4; ++k)
      tris[i].s[k] = g.tris[i][k];
  b.tris.upload(ctx, q, tris);
  b.tri_material.upload(ctx, q, g.tri_material);
  std::vector<cl_float4> normals(g.tris.size());
  std::memcpy(normals.data(), g.tri_normal.data(), normals.size() * sizeof(cl_float4));
  b.tri_normal.upload(ctx, q, normals);
  b.materials.upload(ctx, q, g.materials);
  b.vtx_uvs.upload(ctx, q, g.uvs);
}

void upload_texture_buffers(cl::Context& ctx, cl::CommandQueue& q, const Scene& scene, bool textured, SceneBuffers& b) {
  TextureArrays a = textured ? build_texture_arrays(scene) : TextureArrays{};
  b.mat_maps.upload(ctx, q, a.mat_maps);
  b.textures.upload(ctx, q, a.textures);
  b.tex_levels.upload(ctx, q, a.levels);
  b.tex_texels.upload(ctx, q, a.texels);
}

void SceneBuffers::report(std::vector<AllocatedBuffer>& out) const {
  report_all(out, mesh_pos, mesh_nrm, block_object, vertex_material, tris, tri_material, tri_normal, materials, lights,
             vtx_uvs, mat_maps, textures, tex_levels, tex_texels);
}

void ViewBuffers::reserve(cl::Context& ctx, const FrameBufferSizes& sizes, std::size_t view_count) {
  vtx.reserve(ctx, sizes.vtx);
  setup_tris.reserve(ctx, sizes.setup_tris);
  reserve_bin_counts(ctx, sizes.max_view_tiles);
  bin_offsets.reserve(ctx, sizes.max_view_tiles + 1);
  bin_tri_ids.reserve(ctx, sizes.bin_tri_ids);
  bin_wide_ids.reserve(ctx, CLR_BIN_WIDE_MAX);
  counters.reserve(ctx, kCounterStride * view_count);
}

void ViewBuffers::report(std::vector<AllocatedBuffer>& out) const {
  report_all(out, xforms, vtx, setup_tris, bin_counts, bin_offsets, bin_tri_ids, bin_wide_ids, counters);
}

void ShadeBuffers::reserve(cl::Context& ctx, cl::CommandQueue& q, const FrameBufferSizes& sizes,
                           const clr_ViewParams& camera, bool rgb8_output) {
  if (sizes.vtx_colors)
    vtx_colors.reserve(ctx, sizes.vtx_colors);
  if (sizes.tri_colors)
    tri_colors.reserve(ctx, sizes.tri_colors);
  bool vis_new = vis.reserve(ctx, sizes.vis);
  if (vis_new || vis_state_tiles_x != camera.tiles_x || vis_state_tiles_y != camera.tiles_y) {
    vis_tile_state.upload(ctx, q, std::vector<std::uint32_t>(sizes.camera_tiles, 1u));
    vis_state_tiles_x = camera.tiles_x;
    vis_state_tiles_y = camera.tiles_y;
  }
  if (sizes.oit_heads) {
    oit_heads.reserve(ctx, sizes.oit_heads);
    oit_nodes.reserve(ctx, sizes.oit_nodes);
  }
  if (sizes.oit_accum)
    oit_accum.reserve(ctx, sizes.oit_accum);
  color.reserve(ctx, sizes.color);
  if (rgb8_output)
    out_rgb8.reserve(ctx, sizes.output);
  else
    out_float.reserve(ctx, sizes.output);
}

void ShadeBuffers::report(std::vector<AllocatedBuffer>& out) const {
  report_all(out, vtx_colors, tri_colors, vis, vis_tile_state, oit_heads, oit_nodes, oit_accum, color, out_rgb8,
             out_float);
}

void ShadowBuffers::report(std::vector<AllocatedBuffer>& out) const {
  report_all(out, lights, views, maps, map_tile_state, planar_mask, object_receivers, volume_stencil);
}

} // namespace clr
