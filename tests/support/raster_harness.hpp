// Runs setup -> bin -> raster of the real kernels on triangles given directly
// in homogeneous sample space (X, Y, W, D per vertex: sample x = X/W), so
// kernel tests control every coordinate exactly (vertices on the subpixel grid).
#pragma once

#include "passes/raster_pass.hpp"
#include "support/cl_fixture.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace clr::test {

struct HarnessVertex {
  float X, Y, W, D;
};
struct HarnessTri {
  HarnessVertex v[3];
};

struct HarnessResult {
  std::uint32_t pitch = 0;
  std::vector<std::uint32_t> counts; // coverage_count mode
  std::vector<std::uint64_t> keys;   // visibility mode
  std::vector<std::uint32_t> depth;  // depth_only mode
  clr_Counters counters{};
  std::uint32_t at(int x, int y) const { return counts[std::size_t(y) * pitch + x]; }
  std::uint64_t key(int x, int y) const { return keys[std::size_t(y) * pitch + x]; }
};

struct HarnessOptions {
  int width = 64, height = 64;
  bool orthographic = true; // depth interpolated as D (else as 1/D)
  bool cull_back = false;
  float near = 1e-3f, far = 1e9f;
  // Reverse every tile's bin list between binning and rasterisation: the
  // scatter's order within a tile depends on thread timing, so results must
  // not depend on it (on PoCL it comes out ascending, which hides a
  // first-wins bug).
  bool reverse_bin_order = false;
  // Depth-only: raster these first into the same target and tile state (a
  // previous build of the map), then the triangles under test without a
  // clear, as a rebuilt shadow map is; the result must not show the first.
  std::vector<HarnessTri> earlier;
  // CLR_BIN_WIDE_TILES for the bin programs (0: bin.cl's default): low, so
  // small views share out their triangles' walks too.
  int bin_wide_tiles = 0;
};

// A vertex at sample-space position (x, y) with depth d, w = 1.
inline HarnessVertex screen_vertex(double x, double y, double d = 1.0) {
  return {float(x), float(y), 1.0f, float(d)};
}

HarnessResult run_raster(const std::vector<HarnessTri>& tris, RasterMode mode, const HarnessOptions& options = {});

} // namespace clr::test
