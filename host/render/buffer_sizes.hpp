// The sizes of the renderer's device buffers, from one source: the feature
// plan reports them (`clraster plan`) and the renderer reserves them, both
// from the functions here, which read only the shared record sizes and
// constants (kernels/clr_shared.h) and the capacity policy.
// tests/e2e/test_buffer_sizes.cpp checks the plan against what a renderer
// actually holds after a frame of each bench scene.
#pragma once

#include "cl/device_buffer.hpp"
#include "clr_shared.h"
#include "render/capacity_policy.hpp"

#include <CL/opencl.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace clr {

struct FeaturePlan;

// What the flattened scene (render/scene_geometry.hpp) holds, as far as
// buffer sizes go.
struct GeometryLayout {
  std::uint32_t vertex_stride = 0; // padded vertex count
  std::uint32_t tri_count = 0, tri_stride = 0;
};

// The padded sample grid of a view of width x height samples: whole tiles,
// so CLR_BLOCK-sample rows never go out of bounds.
inline std::uint32_t tiles_across(std::uint32_t samples, std::uint32_t tile) {
  return (samples + tile - 1) / tile;
}

// Shadow geometry (planar projections, volumes): `per_tri` triangles of 3
// vertices written per scene triangle into clip records of `vertex_stride`.
struct ShadowGeometrySizes {
  std::uint32_t tris = 0, vertex_stride = 0;
  std::size_t vtx_floats = 0;
};
ShadowGeometrySizes shadow_geometry_sizes(std::uint32_t scene_tris, std::uint32_t per_tri);
// Its index buffer: triangle i is vertices 3i, 3i+1, 3i+2 of object 0.
std::vector<cl_uint4> shadow_geometry_tris(std::uint32_t count);

// Element counts of the frame's buffers (what DeviceBuffer::reserve is given);
// 0 for a buffer the plan does not need.
struct FrameBufferSizes {
  std::size_t samples = 0;      // the camera's padded sample grid
  std::size_t camera_tiles = 0; // its tiles
  std::size_t max_view_tiles = 0;
  std::size_t vtx = 0, setup_tris = 0, bin_tri_ids = 0;
  std::size_t vtx_colors = 0, tri_colors = 0;
  std::size_t vis = 0, color = 0;
  std::size_t planar_mask = 0, volume_stencil = 0;
  std::size_t oit_heads = 0, oit_nodes = 0, oit_accum = 0;
  std::size_t output = 0; // 3 per pixel (bytes or floats)
  std::size_t shadow_maps = 0;
};
FrameBufferSizes frame_buffer_sizes(const FeaturePlan& plan, const GeometryLayout& layout, const FrameCapacities& caps);

// A buffer as allocated: its name and bytes.
struct AllocatedBuffer {
  std::string name;
  std::uint64_t bytes = 0;
};
template <class T> AllocatedBuffer allocated(const DeviceBuffer<T>& b) {
  return {b.name(), b.bytes()};
}

} // namespace clr
