// How big things are made, in one place: the work-group sizes of every launch
// (launch::), and the capacities of the buffers whose need is known only on
// the device (raster triangles, bin entries, transparent fragments): their
// first guesses, how they grow after a frame overflowed, and how often a
// frame is rendered again (CudaRaster-style: count, grow, re-render). What
// the kernels must agree on (lanes, triangles per work-item, the setup and
// raster groups) is in kernels/clr_shared.h; this file names the rest.
#pragma once

#include "clr_shared.h"

#include <cstddef>
#include <cstdint>

namespace clr {

namespace launch {

// Work-items to cover `count` elements, `per_item` each.
constexpr std::size_t items_for(std::size_t count, std::size_t per_item) {
  return (count + per_item - 1) / per_item;
}

// Work-group sizes. Kernels that do not read their group or local ids have
// them resized by the determinism tests (cl/launcher.hpp); the images must
// not depend on them.
constexpr std::size_t kClearGroup = 64;
constexpr std::size_t kVertexGroup = 8;                // CLR_VERTEX_BLOCK vertices (or triangles) per item
constexpr std::size_t kSetupGroup = CLR_SETUP_GROUP;   // lanes() triangles per item
constexpr std::size_t kBinGroup = 64;                  // CLR_BIN_COUNT_TRIS raster triangles per item
constexpr std::size_t kRasterGroup = CLR_RASTER_GROUP; // one tile per item
// shade: neighbouring lanes()-sample parts of one row per group (one
// stream of visibility keys; docs/performance.md)
constexpr std::size_t kShadeGroupX = 8;
constexpr std::size_t kOutputRowGroupY = 8;      // output, no filter: rows of lanes() pixels
constexpr std::size_t kPixelGroupX = 64;         // one item per pixel or sample: output, resolve, composite
constexpr std::size_t kShadowGeometryGroup = 64; // planar projection, volume extrusion: a triangle per item
constexpr std::size_t kTileSortGroup = 16;       // transparency `sorted`: a tile per item

} // namespace launch

// The capacities of one frame's device-sized buffers.
struct FrameCapacities {
  std::uint32_t raster_tris = 0; // setup_tris records
  std::uint32_t bin_entries = 0; // bin_tri_ids entries
  std::uint32_t oit_nodes = 0;   // linked-list transparency: the node pool (0: no pool)
};

// What a frame's views needed (the largest of their counters).
struct FrameNeeds {
  std::uint32_t raster_tris = 0, bin_entries = 0, oit_nodes = 0;
};

// A view's parameters with the frame's scene triangle count and capacities.
inline clr_ViewParams with_capacities(clr_ViewParams p, std::uint32_t tri_count, const FrameCapacities& c) {
  p.tri_count = tri_count;
  p.raster_capacity = c.raster_tris;
  p.bin_capacity = c.bin_entries;
  return p;
}

class CapacityPolicy {
public:
  // A frame that still overflows after this many re-renders is an error.
  static constexpr int kMaxRetries = 6;

  // `oit_memory_cap`: bytes the node pool may take (RenderOptions); `oit_pool`:
  // whether the scene has a linked-list pool at all.
  CapacityPolicy(std::size_t oit_memory_cap, bool oit_pool) : oit_memory_cap_(oit_memory_cap), oit_pool_(oit_pool) {}

  // First guesses for a scene of `tri_count` triangles and `samples` camera
  // samples (most triangles need one raster triangle and cover one or two
  // tiles; most samples hold at most one transparent fragment).
  FrameCapacities first(std::uint32_t tri_count, std::uint64_t samples) const;
  // Grows `c` to what `need` asks (with room to spare); true when the frame
  // must be rendered again. The node pool grows up to the memory cap, beyond
  // which fragments are dropped (counted) rather than re-rendered.
  bool grow(FrameCapacities& c, const FrameNeeds& need) const;
  std::uint32_t max_oit_nodes() const;

private:
  std::size_t oit_memory_cap_;
  bool oit_pool_;
};

} // namespace clr
