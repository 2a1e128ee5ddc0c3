// Raster stage (setup -> bin -> raster) against the exact host reference:
// coverage with the top-left rule, watertight shared edges, nearest-wins depth
// with triangle-id tie-breaks.
#include "support/raster_harness.hpp"
#include "support/ref_raster.hpp"

#include <algorithm>
#include <cstring>
#include <gtest/gtest.h>
#include <random>

namespace clr::test {
namespace {

constexpr int kRasterW = 64, kRasterH = 48;

HarnessTri tri2d(double x0, double y0, double x1, double y1, double x2, double y2, double d = 1.0) {
  return {{screen_vertex(x0, y0, d), screen_vertex(x1, y1, d), screen_vertex(x2, y2, d)}};
}

SnappedTri snapped(const HarnessTri& t) {
  return snap({t.v[0].X, t.v[1].X, t.v[2].X}, {t.v[0].Y, t.v[1].Y, t.v[2].Y});
}

// Reference count of covering triangles per sample (each triangle tested over
// its snapped bounding box, clamped to the view).
std::vector<std::uint32_t> ref_counts(const std::vector<HarnessTri>& tris, int w, int h) {
  std::vector<std::uint32_t> counts(std::size_t(w) * h, 0);
  for (const HarnessTri& t : tris) {
    SnappedTri s = snapped(t);
    auto lo = [](std::int64_t a, std::int64_t b, std::int64_t c) { return std::min({a, b, c}) / 256 - 1; };
    auto hi = [](std::int64_t a, std::int64_t b, std::int64_t c) { return std::max({a, b, c}) / 256 + 1; };
    int x0 = int(std::max<std::int64_t>(0, lo(s.x[0], s.x[1], s.x[2])));
    int x1 = int(std::min<std::int64_t>(w - 1, hi(s.x[0], s.x[1], s.x[2])));
    int y0 = int(std::max<std::int64_t>(0, lo(s.y[0], s.y[1], s.y[2])));
    int y1 = int(std::min<std::int64_t>(h - 1, hi(s.y[0], s.y[1], s.y[2])));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        counts[std::size_t(y) * w + x] += ref_covers(s, x, y);
  }
  return counts;
}

// Compares kernel counts with the reference; returns the number of mismatching samples.
int count_mismatches(const HarnessResult& got, const std::vector<std::uint32_t>& want, int w, int h) {
  int bad = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (got.at(x, y) != want[std::size_t(y) * w + x]) {
        if (++bad <= 5)
          ADD_FAILURE() << "sample (" << x << ", " << y << "): kernel " << got.at(x, y)
                        << " covering triangles, reference " << want[std::size_t(y) * w + x];
      }
  return bad;
}

// A coordinate on the subpixel grid; a third of them exactly on sample centres,
// so edges and vertices through centres are exercised.
double grid_coord(std::mt19937& rng, int extent) {
  std::uniform_int_distribution<int> sub(-8 * 256, (extent + 8) * 256);
  int v = sub(rng);
  if (rng() % 3 == 0)
    v = (v / 256) * 256 + 128;
  return v / 256.0;
}

TEST(Raster, RandomTrianglesMatchExactTopLeftCoverage) {
  std::mt19937 rng(1234);
  HarnessOptions o;
  o.width = kRasterW;
  o.height = kRasterH;
  for (int batch = 0; batch < 40; ++batch) {
    std::vector<HarnessTri> tris;
    for (int i = 0; i < 50; ++i) {
      double x0 = grid_coord(rng, kRasterW), y0 = grid_coord(rng, kRasterH);
      double x1 = grid_coord(rng, kRasterW), y1 = grid_coord(rng, kRasterH);
      double x2 = grid_coord(rng, kRasterW), y2 = grid_coord(rng, kRasterH);
      switch (rng() % 4) { // axis-aligned edges are where fill rules go wrong
      case 0:
        y1 = y0;
        break;
      case 1:
        x1 = x0;
        break;
      default:
        break;
      }
      tris.push_back(tri2d(x0, y0, x1, y1, x2, y2));
    }
    HarnessResult r = run_raster(tris, RasterMode::coverage_count, o);
    ASSERT_EQ(count_mismatches(r, ref_counts(tris, kRasterW, kRasterH), kRasterW, kRasterH), 0) << "batch " << batch;
  }
}

// Triangles over a view of w x h with each vertex anywhere in it (most span
// many tiles), a quarter with an axis-aligned edge.
std::vector<HarnessTri> random_view_triangles(std::mt19937& rng, int count, int w, int h) {
  std::vector<HarnessTri> tris;
  for (int i = 0; i < count; ++i) {
    double x0 = grid_coord(rng, w), y0 = grid_coord(rng, h);
    double x1 = grid_coord(rng, w), y1 = grid_coord(rng, h);
    double x2 = grid_coord(rng, w), y2 = grid_coord(rng, h);
    if (rng() % 4 == 0)
      y1 = y0;
    tris.push_back(tri2d(x0, y0, x1, y1, x2, y2));
  }
  return tris;
}

// bin.cl shares a wide triangle's tile walk out over CLR_BIN_WIDE_SPLIT
// work-items (bin_count_wide, bin_scatter_wide). With the threshold at 2
// tiles nearly every triangle takes that path; a tile missing from a list, or
// listed twice, shows as a wrong count.
TEST(Raster, WideTrianglesSharedOutMatchExactCoverage) {
  std::mt19937 rng(4321);
  HarnessOptions o;
  o.width = 256;
  o.height = 192;
  o.bin_wide_tiles = 2;
  for (int batch = 0; batch < 8; ++batch) {
    std::vector<HarnessTri> tris = random_view_triangles(rng, 60, o.width, o.height);
    HarnessResult r = run_raster(tris, RasterMode::coverage_count, o);
    EXPECT_GT(r.counters.bin_wide, 30u) << "batch " << batch << ": the wide path was not taken";
    EXPECT_LE(r.counters.bin_wide, 60u) << "batch " << batch;
    ASSERT_EQ(count_mismatches(r, ref_counts(tris, o.width, o.height), o.width, o.height), 0) << "batch " << batch;
  }
}

// More wide triangles than bin_count lists (CLR_BIN_WIDE_MAX): the rest walk
// alone, and bin_scatter must skip exactly the listed ones.
TEST(Raster, WideTrianglesBeyondTheListWalkAlone) {
  std::mt19937 rng(777);
  HarnessOptions o;
  o.width = 128;
  o.height = 96;
  o.bin_wide_tiles = 2;
  o.reverse_bin_order = true;
  std::vector<HarnessTri> tris;
  std::uniform_real_distribution<double> at(-4.0, 132.0), size(20.0, 40.0);
  for (int i = 0; i < CLR_BIN_WIDE_MAX + 400; ++i) { // boxes of 2x2 tiles or more
    double x = at(rng), y = at(rng) * 0.75, s = size(rng);
    tris.push_back(tri2d(x, y, x + s, y + s * 0.25, x + s * 0.5, y + s));
  }
  HarnessResult r = run_raster(tris, RasterMode::coverage_count, o);
  EXPECT_GT(r.counters.bin_wide, std::uint32_t(CLR_BIN_WIDE_MAX));
  ASSERT_EQ(count_mismatches(r, ref_counts(tris, o.width, o.height), o.width, o.height), 0);
}

// At the default threshold: a floor of two triangles over a 1024^2 view (64x64
// tiles; each triangle's box is the whole view) and a few small ones on it.
TEST(Raster, FloorUnderManySmallTrianglesCoversOnce) {
  HarnessOptions o;
  o.width = 1024;
  o.height = 1024;
  std::vector<HarnessTri> tris = {tri2d(-3.3, -2.1, 1030.7, -2.1, 1030.7, 1027.5),
                                  tri2d(-3.3, -2.1, 1030.7, 1027.5, -3.3, 1027.5)};
  std::mt19937 rng(55);
  std::uniform_real_distribution<double> at(0.0, 1000.0);
  for (int i = 0; i < 200; ++i) {
    double x = at(rng), y = at(rng);
    tris.push_back(tri2d(x, y, x + 9.5, y + 1.25, x + 3.75, y + 7.0));
  }
  HarnessResult r = run_raster(tris, RasterMode::coverage_count, o);
  EXPECT_EQ(r.counters.bin_wide, 2u);
  ASSERT_EQ(count_mismatches(r, ref_counts(tris, o.width, o.height), o.width, o.height), 0);
}

TEST(Raster, EdgesThroughSampleCentresFollowTopLeftRule) {
  // A square of two triangles whose edges pass exactly through sample centres.
  // Samples on the left and top edges are in, right and bottom out.
  HarnessOptions o;
  o.width = 16;
  o.height = 16;
  std::vector<HarnessTri> tris = {tri2d(2.5, 2.5, 10.5, 2.5, 10.5, 10.5), tri2d(2.5, 2.5, 10.5, 10.5, 2.5, 10.5)};
  HarnessResult r = run_raster(tris, RasterMode::coverage_count, o);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      std::uint32_t want = (x >= 2 && x < 10 && y >= 2 && y < 10) ? 1 : 0;
      ASSERT_EQ(r.at(x, y), want) << "sample " << x << "," << y;
    }
}

// Triangles of a mesh sharing edges and vertices cover each sample once.
void expect_exactly_once(const std::vector<HarnessTri>& tris, int w, int h) {
  HarnessOptions o;
  o.width = w;
  o.height = h;
  HarnessResult r = run_raster(tris, RasterMode::coverage_count, o);
  std::vector<std::uint32_t> want = ref_counts(tris, w, h);
  EXPECT_EQ(count_mismatches(r, want, w, h), 0);
  int covered = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      ASSERT_LE(r.at(x, y), 1u) << "double coverage at " << x << "," << y;
      covered += int(r.at(x, y));
    }
  EXPECT_GT(covered, 0);
}

TEST(Raster, SliverFanAroundSampleCentreCoversOnce) {
  // 200 long slivers meeting at a vertex on a sample centre, closing a full turn.
  std::vector<HarnessTri> tris;
  const double cx = 32.5, cy = 24.5, r = 40.0;
  const int n = 200;
  auto ring = [&](int i) {
    double a = 2.0 * 3.14159265358979 * i / n;
    return std::pair<double, double>{std::round((cx + r * std::cos(a)) * 256) / 256,
                                     std::round((cy + r * std::sin(a)) * 256) / 256};
  };
  for (int i = 0; i < n; ++i) {
    auto [x1, y1] = ring(i);
    auto [x2, y2] = ring(i + 1);
    tris.push_back(tri2d(cx, cy, x1, y1, x2, y2));
  }
  expect_exactly_once(tris, kRasterW, kRasterH);
}

TEST(Raster, JitteredGridMeshCoversOnce) {
  // A grid of quads split into triangles, vertices jittered on the subpixel grid
  // (half of the grid lines exactly on sample centres), both diagonal directions.
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> jitter(-90, 90);
  const int nx = 9, ny = 7;
  std::vector<std::pair<double, double>> v;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      bool centre = (i + j) % 2 == 0;
      double x = i * 7.0 + 0.5 + (centre ? 0 : jitter(rng) / 256.0);
      double y = j * 6.5 + 0.5 + (centre ? 0 : jitter(rng) / 256.0);
      v.emplace_back(x, y);
    }
  std::vector<HarnessTri> tris;
  auto at = [&](int i, int j) { return v[std::size_t(j) * (nx + 1) + i]; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      auto a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if ((i + j) % 2) {
        tris.push_back(tri2d(a.first, a.second, b.first, b.second, c.first, c.second));
        tris.push_back(tri2d(a.first, a.second, c.first, c.second, d.first, d.second));
      } else {
        tris.push_back(tri2d(a.first, a.second, b.first, b.second, d.first, d.second));
        tris.push_back(tri2d(b.first, b.second, c.first, c.second, d.first, d.second));
      }
    }
  expect_exactly_once(tris, kRasterW, kRasterH);
}

TEST(Raster, NearestDepthWinsAndTiesGoToLowerTriangleId) {
  HarnessOptions o;
  o.width = 32;
  o.height = 32;
  // Three full-screen triangles: id 0 at depth 5, id 1 at depth 2, id 2 at depth 2.
  std::vector<HarnessTri> tris = {tri2d(-40, -40, 200, -40, -40, 200, 5.0), tri2d(-40, -40, 200, -40, -40, 200, 2.0),
                                  tri2d(-40, -40, 200, -40, -40, 200, 2.0)};
  // The raster kernel meets a tile's triangles in bin order, which the
  // scatter's atomics leave to thread timing: ascending and reversed, the
  // lower id wins.
  for (bool reversed : {false, true}) {
    o.reverse_bin_order = reversed;
    HarnessResult r = run_raster(tris, RasterMode::visibility, o);
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        std::uint64_t k = r.key(x, y);
        ASSERT_EQ(std::uint32_t(k) & CLR_KEY_ID_MASK, 1u) << "sample " << x << "," << y;
        float depth;
        std::uint32_t hi = std::uint32_t(k >> 32);
        std::memcpy(&depth, &hi, 4); // orthographic harness: the key holds d itself
        ASSERT_FLOAT_EQ(depth, 2.0f);
      }
  }
}

TEST(Raster, DepthInterpolationIsExactAtVerticesAndOrdered) {
  // Two interpenetrating triangles: which one is nearer switches along x.
  HarnessOptions o;
  o.width = 32;
  o.height = 32;
  std::vector<HarnessTri> tris = {
      {{screen_vertex(-8, -8, 1.0), screen_vertex(40, -8, 3.0), screen_vertex(-8, 40, 1.0)}},
      {{screen_vertex(-8, -8, 3.0), screen_vertex(40, -8, 1.0), screen_vertex(-8, 40, 3.0)}}};
  HarnessResult r = run_raster(tris, RasterMode::visibility, o);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) {
      double s = (x + 0.5 + 8) / 48.0 + 0 * y; // barycentric weight of vertex 1 along x
      double d0 = 1.0 + 2.0 * s, d1 = 3.0 - 2.0 * s;
      if (std::abs(d0 - d1) < 1e-3 || x + y > 30)
        continue; // the crossing line, or outside both triangles
      std::uint32_t want = d0 < d1 ? 0u : 1u;
      ASSERT_EQ(std::uint32_t(r.key(x, y)) & CLR_KEY_ID_MASK, want) << "sample " << x << "," << y;
    }
}

// A rebuilt shadow map is rastered into the atlas without a clear: empty
// tiles whose rows already hold only CLEAR are skipped (raster.cl's tile
// state). Tiles the earlier build covered must come out CLEAR all the same.
TEST(Raster, DepthOnlyRebuildLeavesNothingOfTheEarlierMap) {
  HarnessOptions o;
  o.width = kRasterW;
  o.height = kRasterH;
  // The earlier build: the whole view covered, at two depths.
  o.earlier = {tri2d(-4, -4, kRasterW + 60, -4, -4, kRasterH + 60, 0.5),
               tri2d(kRasterW + 4, kRasterH + 4, -60, kRasterH + 4, kRasterW + 4, -60, 0.7)};
  // Now: one small triangle in the lower right (most tiles empty).
  std::vector<HarnessTri> now = {tri2d(40.3, 30.2, 60.7, 33.9, 47.1, 45.6, 0.25)};
  HarnessResult rebuilt = run_raster(now, RasterMode::depth_only, o);
  HarnessOptions fresh_options = o;
  fresh_options.earlier.clear();
  HarnessResult fresh = run_raster(now, RasterMode::depth_only, fresh_options);
  int drawn = 0;
  for (int y = 0; y < kRasterH; ++y)
    for (int x = 0; x < kRasterW; ++x) {
      std::size_t i = std::size_t(y) * rebuilt.pitch + x;
      ASSERT_EQ(rebuilt.depth[i], fresh.depth[i]) << "sample " << x << "," << y;
      drawn += fresh.depth[i] != CLR_DEPTH_CLEAR;
    }
  EXPECT_GT(drawn, 50);                      // the small triangle is there
  EXPECT_LT(drawn, kRasterW * kRasterH / 4); // and most of the map is empty
  // And the earlier build itself came out whole (every tile stored).
  HarnessResult earlier = run_raster(o.earlier, RasterMode::depth_only, fresh_options);
  for (int y = 0; y < kRasterH; ++y)
    for (int x = 0; x < kRasterW; ++x)
      ASSERT_NE(earlier.depth[std::size_t(y) * earlier.pitch + x], CLR_DEPTH_CLEAR) << x << "," << y;
}

} // namespace
} // namespace clr::test
