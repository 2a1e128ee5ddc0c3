// The device buffers of a render, grouped by lifetime and named
// <producer>_<content>: scene buffers are uploaded once per scene, view
// buffers are reused by every view of a frame (camera, then light views),
// shade buffers belong to the camera view. All grow on demand and are reused
// frame to frame (DeviceBuffer never shrinks).
#pragma once

#include "cl/device_buffer.hpp"
#include "clr_shared.h"
#include "render/buffer_sizes.hpp"
#include "scene/scene.hpp"

#include <CL/opencl.hpp>
#include <cstdint>
#include <vector>

namespace clr {

struct SceneBuffers {
  DeviceBuffer<float> mesh_pos{"mesh_pos"}; // 3 SoA arrays, object space
  DeviceBuffer<float> mesh_nrm{"mesh_nrm"};
  DeviceBuffer<std::uint32_t> block_object{"block_object"};
  DeviceBuffer<std::uint32_t> vertex_material{"vertex_material"};
  DeviceBuffer<cl_uint4> tris{"tris"}; // v0, v1, v2, object
  DeviceBuffer<std::uint32_t> tri_material{"tri_material"};
  DeviceBuffer<cl_float4> tri_normal{"tri_normal"}; // object-space face normals
  DeviceBuffer<clr_Material> materials{"materials"};
  DeviceBuffer<clr_Light> lights{"lights"};
  // Textures (render/texture_upload.hpp); the minimum allocation in untextured scenes.
  DeviceBuffer<float> vtx_uvs{"vtx_uvs"};
  DeviceBuffer<clr_MaterialMaps> mat_maps{"mat_maps"};
  DeviceBuffer<clr_Texture> textures{"textures"};
  DeviceBuffer<clr_TexLevel> tex_levels{"tex_levels"};
  DeviceBuffer<std::uint32_t> tex_texels{"tex_texels"};
  std::uint32_t vertex_stride = 0, block_count = 0, tri_count = 0, tri_stride = 0;
  void report(std::vector<AllocatedBuffer>& out) const;
};

struct SceneGeometry;
// Uploads the flattened scene (everything but the lights, which are per frame).
void upload_scene_buffers(cl::Context& ctx, cl::CommandQueue& q, const SceneGeometry& geometry, SceneBuffers& b);
// Uploads the scene's textures (render/texture_upload.hpp); the host arrays are
// freed when it returns (the pyramids stay with the scene).
void upload_texture_buffers(cl::Context& ctx, cl::CommandQueue& q, const Scene& scene, bool textured, SceneBuffers& b);

// Per-view counters sit kCounterStride elements apart so each view's slot is
// a sub-buffer at a 128-byte-aligned offset.
constexpr std::size_t kCounterStride = 2;
static_assert(kCounterStride * sizeof(clr_Counters) == 128);

struct ViewBuffers {
  DeviceBuffer<clr_ObjectXform> xforms{"xforms"}; // every view's, object_count apart
  DeviceBuffer<float> vtx{"vtx"};                 // CLR_VTX_* components
  DeviceBuffer<clr_RasterTri> setup_tris{"setup_tris"};
  DeviceBuffer<std::uint32_t> bin_counts{"bin_counts"};   // per tile; 0 between bin passes (bin.cl)
  DeviceBuffer<std::uint32_t> bin_offsets{"bin_offsets"}; // per tile + 1 (total)
  DeviceBuffer<std::uint32_t> bin_tri_ids{"bin_tri_ids"};
  DeviceBuffer<std::uint32_t> bin_wide_ids{"bin_wide_ids"}; // CLR_BIN_WIDE_MAX: bin_count's wide triangles
  DeviceBuffer<clr_Counters> counters{"counters"};          // kCounterStride per view
  // The view being enqueued: sub-buffers of xforms and counters; and the
  // camera view's xforms, which shading reads after other views ran.
  cl::Buffer view_xforms, view_counters, camera_xforms;
  // bin_scatter leaves every tile counter at 0 for the next bin pass; a newly
  // allocated buffer is cleared once by the first (BinPass).
  bool bin_counts_zero = false;
  void reserve_bin_counts(cl::Context& ctx, std::size_t tiles) {
    if (bin_counts.reserve(ctx, tiles))
      bin_counts_zero = false;
  }
  // The sub-buffers are made once per view and kept while their parents are
  // the same allocations: creating and releasing them every frame was host
  // time on the render path (the cached ones hold their parents, so a grown
  // parent is a different cl_mem).
  void select_view(std::size_t view, std::size_t object_count) {
    if (views_of_.xforms != xforms.buffer()() || views_of_.counters != counters.buffer()() ||
        views_of_.objects != object_count) {
      view_subs_.clear();
      views_of_ = {xforms.buffer()(), counters.buffer()(), object_count};
    }
    if (view >= view_subs_.size())
      view_subs_.resize(view + 1);
    ViewSubBuffers& s = view_subs_[view];
    if (!s.xforms()) {
      s.xforms = xforms.sub(view * object_count, object_count);
      s.counters = counters.sub(view * kCounterStride, 1);
    }
    view_xforms = s.xforms;
    view_counters = s.counters;
  }
  // Room for a frame of `view_count` views (sizes: render/buffer_sizes.hpp).
  void reserve(cl::Context& ctx, const FrameBufferSizes& sizes, std::size_t view_count);
  void report(std::vector<AllocatedBuffer>& out) const;

private:
  struct ViewSubBuffers {
    cl::Buffer xforms, counters;
  };
  struct Parents {
    cl_mem xforms = nullptr, counters = nullptr;
    std::size_t objects = 0;
  };
  std::vector<ViewSubBuffers> view_subs_;
  Parents views_of_;
};

struct ShadeBuffers {
  DeviceBuffer<float> vtx_colors{"vtx_colors"};                 // vertex_light output
  DeviceBuffer<float> tri_colors{"tri_colors"};                 // face_light output
  DeviceBuffer<cl_ulong> vis{"vis"};                            // depth|id key per sample
  DeviceBuffer<std::uint32_t> vis_tile_state{"vis_tile_state"}; // per tile: 0 = only CLEAR keys (raster.cl)
  std::uint32_t vis_state_tiles_x = 0, vis_state_tiles_y = 0;   // the layout vis_tile_state describes
  DeviceBuffer<std::uint32_t> oit_heads{"oit_heads"};           // linked-list head per sample
  DeviceBuffer<clr_OitNode> oit_nodes{"oit_nodes"};             // the node pool (grown on overflow)
  DeviceBuffer<cl_long> oit_accum{"oit_accum"};                 // weighted: 5 fixed-point planes
  DeviceBuffer<float> color{"color"};                           // 3 planes of the padded sample grid
  DeviceBuffer<std::uint8_t> out_rgb8{"out_rgb8"};
  DeviceBuffer<float> out_float{"out_float"};
  // Room for the camera view's frame; a new or re-laid-out visibility buffer
  // gets every tile's state 1 (content unknown).
  void reserve(cl::Context& ctx, cl::CommandQueue& q, const FrameBufferSizes& sizes, const clr_ViewParams& camera,
               bool rgb8_output);
  void report(std::vector<AllocatedBuffer>& out) const;
};

struct ShadowBuffers {
  DeviceBuffer<clr_ShadowLight> lights{"shadow_lights"}; // per slot
  DeviceBuffer<clr_ShadowView> views{"shadow_views"};    // per shadow-map face
  DeviceBuffer<std::uint32_t> maps{"shadow_maps"};       // every face's depth keys
  // Per tile of every face: 0 when its rows in `maps` hold only CLEAR (raster.cl
  // skips storing an empty one again); faces at map_tile_offsets.
  DeviceBuffer<std::uint32_t> map_tile_state{"shadow_map_tile_state"};
  std::vector<std::size_t> map_tile_offsets;
  DeviceBuffer<std::uint32_t> planar_mask{"planar_mask"};           // per camera sample: bit per planar slot
  DeviceBuffer<std::uint32_t> object_receivers{"object_receivers"}; // per object: planar slots it receives
  DeviceBuffer<std::int32_t> volume_stencil{"volume_stencil"};      // per volume slot, per camera sample
  void report(std::vector<AllocatedBuffer>& out) const;
};

// The padded sample grid of a view: whole tiles, so 16-lane rows never go out of bounds.
struct SampleGrid {
  std::uint32_t pitch = 0, rows = 0; // samples per row, rows
  std::size_t count() const { return std::size_t(pitch) * rows; }
};

// The views' tiles_x, tiles_y are tiles_across(width, CLR_TILE_W), tiles_across(height, 2^tile_h_log2).
inline SampleGrid sample_grid(const clr_ViewParams& v) {
  return {v.tiles_x * CLR_TILE_W, v.tiles_y << v.tile_h_log2};
}

} // namespace clr
