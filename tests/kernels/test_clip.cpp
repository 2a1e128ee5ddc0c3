// Near-plane and guard-band clipping: triangles crossing the near plane (some
// vertices far behind the eye) are clipped, never dropped or wrapped, and a
// mesh stays watertight after clipping splits its triangles.
#include "support/raster_harness.hpp"

#include <gtest/gtest.h>

namespace clr::test {
namespace {

constexpr int kW = 96, kH = 64;
constexpr double kProj = 1.2; // 1/tan(fov/2)

// View-space point -> homogeneous sample space of a kW x kH perspective view.
HarnessVertex project(double x, double y, double z) {
  double d = -z;
  double aspect = double(kW) / kH;
  double X = (kProj / aspect * x + d) * 0.5 * kW;
  double Y = (d - kProj * y) * 0.5 * kH;
  return {float(X), float(Y), float(d), float(d)};
}

// The floor y = -kFloor (close enough below the eye that the near plane cuts
// its visible part), x in [-x_ext, x_ext], z in [z_near, z_far], n x n quads.
constexpr double kFloor = 0.3;
std::vector<HarnessTri> floor_grid(int n, double x_ext, double z0, double z1) {
  std::vector<HarnessTri> tris;
  auto p = [&](int i, int j) { return project(-x_ext + 2 * x_ext * i / n, -kFloor, z0 + (z1 - z0) * j / n); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      tris.push_back({{p(i, j), p(i + 1, j), p(i + 1, j + 1)}});
      tris.push_back({{p(i, j), p(i + 1, j + 1), p(i, j + 1)}});
    }
  return tris;
}

// Where the camera ray through sample (sx, sy) meets the floor: view depth and x, z.
bool ray_floor(int sx, int sy, double& d, double& x, double& z) {
  double aspect = double(kW) / kH;
  double ndc_x = (sx + 0.5) * 2.0 / kW - 1.0, ndc_y = 1.0 - (sy + 0.5) * 2.0 / kH;
  double dx = ndc_x * aspect / kProj, dy = ndc_y / kProj;
  if (dy >= 0)
    return false;
  d = -kFloor / dy;
  x = dx * d;
  z = -d;
  return true;
}

TEST(Clip, FloorThroughNearPlaneIsWatertightAndComplete) {
  HarnessOptions o;
  o.width = kW;
  o.height = kH;
  o.orthographic = false;
  o.near = 0.5f;
  o.far = 1000.0f;
  // Starts 8 units behind the eye: many triangles cross the near plane.
  std::vector<HarnessTri> tris = floor_grid(12, 10.0, 8.0, -30.0);
  HarnessResult r = run_raster(tris, RasterMode::coverage_count, o);
  EXPECT_GT(r.counters.clipped, 0u);
  int covered = 0, near_cut = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      ASSERT_LE(r.at(x, y), 1u) << "double coverage at " << x << "," << y;
      double d, px, pz;
      bool hit = ray_floor(x, y, d, px, pz);
      near_cut += hit && d < 0.5 * 0.98;
      // Exactly-known samples: clearly inside or clearly outside the clipped floor.
      bool inside = hit && d > 0.5 * 1.02 && std::abs(px) < 10 * 0.98 && pz > -30 * 0.98;
      bool outside = !hit || d < 0.5 * 0.98 || std::abs(px) > 10 * 1.02 || pz < -30 * 1.02;
      if (inside) {
        ASSERT_EQ(r.at(x, y), 1u) << "crack at " << x << "," << y;
      }
      if (outside) {
        ASSERT_EQ(r.at(x, y), 0u) << "drawn outside at " << x << "," << y;
      }
      covered += int(r.at(x, y));
    }
  EXPECT_GT(covered, kW * kH / 4);
  EXPECT_GT(near_cut, kW); // the near plane really cut visible rows
}

TEST(Clip, TriangleEntirelyBehindTheEyeDrawsNothing) {
  HarnessOptions o;
  o.width = kW;
  o.height = kH;
  o.orthographic = false;
  o.near = 0.1f;
  std::vector<HarnessTri> tris = {{{project(-1, -1, 2), project(1, -1, 2), project(0, 1, 3)}}};
  HarnessResult r = run_raster(tris, RasterMode::coverage_count, o);
  EXPECT_EQ(r.counters.outside, 1u);
  for (std::uint32_t c : r.counts)
    ASSERT_EQ(c, 0u);
}

TEST(Clip, HugeTriangleCoversTheScreenOnce) {
  // Projected size ~1e5 times the screen: guard-band clipping keeps the snapped
  // coordinates in range and the visible part exact.
  HarnessOptions o;
  o.width = kW;
  o.height = kH;
  o.orthographic = false;
  o.near = 0.1f;
  double big = 1e6;
  std::vector<HarnessTri> tris = {{{project(-big, -big, -5), project(big, -big, -5), project(0, big, -5)}}};
  HarnessResult r = run_raster(tris, RasterMode::coverage_count, o);
  EXPECT_EQ(r.counters.clipped, 1u);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      ASSERT_EQ(r.at(x, y), 1u) << "sample " << x << "," << y;
}

} // namespace
} // namespace clr::test
