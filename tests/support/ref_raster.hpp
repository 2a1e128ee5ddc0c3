// Plain host references for the raster stages, written from the definitions
// (not from the kernels' formulas): snapping to the subpixel grid, and sample
// coverage with the top-left rule as Direct3D states it ("a top edge is exactly
// horizontal and above the other edges; a left edge is not horizontal and on
// the left side of the triangle"), in exact 64-bit integers.
#pragma once

#include <array>
#include <cstdint>

namespace clr::test {

struct SnappedTri {
  std::array<std::int64_t, 3> x, y; // subpixels (1/256 sample)
};

// Rounds sample-space coordinates to the subpixel grid (round half to even, as
// the kernel's convert_int_rte).
SnappedTri snap(const std::array<double, 3>& x, const std::array<double, 3>& y);

// True when the centre of sample (sx, sy) is covered (either winding;
// zero-area triangles cover nothing).
bool ref_covers(const SnappedTri& t, int sx, int sy);

} // namespace clr::test
