#include "render/capacity_policy.hpp"

#include <algorithm>

namespace clr {
namespace {

constexpr std::uint64_t kMaxNodes = 0xFFFFFFF0u; // node indices stay below CLR_OIT_END

// Room for `need`, a 1/divisor share more and `extra`, so a slowly growing
// need re-renders rarely.
std::uint32_t with_headroom(std::uint64_t need, std::uint64_t divisor, std::uint64_t extra = 0) {
  return std::uint32_t(std::min<std::uint64_t>(need + need / divisor + extra, kMaxNodes));
}

} // namespace

std::uint32_t CapacityPolicy::max_oit_nodes() const {
  return std::uint32_t(std::min<std::uint64_t>(oit_memory_cap_ / sizeof(clr_OitNode), kMaxNodes));
}

FrameCapacities CapacityPolicy::first(std::uint32_t tri_count, std::uint64_t samples) const {
  FrameCapacities c;
  c.raster_tris = with_headroom(tri_count, 8, 1024);
  c.bin_entries = 2 * c.raster_tris + 4096;
  c.oit_nodes =
      oit_pool_ ? std::min(std::uint32_t(std::min<std::uint64_t>(samples + 1024, kMaxNodes)), max_oit_nodes()) : 0;
  return c;
}

bool CapacityPolicy::grow(FrameCapacities& c, const FrameNeeds& need) const {
  if (need.raster_tris > c.raster_tris) {
    c.raster_tris = with_headroom(need.raster_tris, 4);
    c.bin_entries = std::max(c.bin_entries, 2 * c.raster_tris);
    return true; // the overflowing view's bin counts were incomplete: recount first
  }
  if (need.bin_entries > c.bin_entries) {
    c.bin_entries = with_headroom(need.bin_entries, 4);
    return true;
  }
  if (oit_pool_ && need.oit_nodes > c.oit_nodes && c.oit_nodes < max_oit_nodes()) {
    c.oit_nodes = std::min(with_headroom(need.oit_nodes, 8, 1024), max_oit_nodes());
    return true;
  }
  return false;
}

} // namespace clr
