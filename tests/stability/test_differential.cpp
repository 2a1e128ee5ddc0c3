// Randomized differential tests of the rasterizer, for a bounded time (a
// minute in CI, 30 s for each of the two tests below; CLRASTER_FUZZ_SECONDS=N runs each for N
// seconds; CLRASTER_FUZZ_SEED=S starts at another seed). Every round is a
// fixed function of its seed, printed on failure, so a failing round can be
// replayed with CLRASTER_FUZZ_SEED.
//
// 1. Harness level (setup -> bin -> raster of the real kernels on triangles in
//    homogeneous sample space, vertices on the subpixel grid at random view
//    depths): coverage counts equal the exact top-left reference
//    (tests/support/ref_raster) at every sample; in visibility mode, every
//    sample's key holds the nearest covering triangle and its depth, where the
//    exact depth is the interpolated 1/d at the sample, in double, from the
//    snapped vertices and the kernel's per-vertex float 1/d: the kernel sums
//    three non-negative float products (E_i converted to float, times z_i) and
//    multiplies by a float 1/area, so it is within 8 ulp: |z - z_exact| <=
//    1e-6 * z_exact. A sample's winner must be within that of the nearest, and
//    among bit-identical triangles the lowest id wins.
// 2. Scene level (the real vertex stage and camera): random triangle soups
//    and perspective cameras, coverage equal to a double ray cast away from
//    edges, and the triangle-id AOV showing the nearest triangle wherever the
//    nearest and the next hit are farther apart in depth than snapping the
//    vertices (<= 1/512 sample) can move them at that sample (their depth
//    change over 2/256 sample along x plus along y) plus 1e-5 relative.
#include "render/view_setup.hpp"
#include "stability_support.hpp"
#include "support/raster_harness.hpp"
#include "support/ref_raster.hpp"
#include "support/scene_builder.hpp"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <gtest/gtest.h>
#include <random>

namespace clr::test {
namespace {

double budget_seconds(double ci_default) {
  if (const char* s = std::getenv("CLRASTER_FUZZ_SECONDS"))
    return std::atof(s);
  return ci_default;
}

std::uint64_t first_seed() {
  if (const char* s = std::getenv("CLRASTER_FUZZ_SEED"))
    return std::strtoull(s, nullptr, 10);
  return 1;
}

class Clock {
public:
  explicit Clock(double seconds) : seconds_(seconds), t0_(std::chrono::steady_clock::now()) {}
  bool running() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count() < seconds_;
  }

private:
  double seconds_;
  std::chrono::steady_clock::time_point t0_;
};

// ---------------------------------------------------------------- harness level

struct ExactTri {
  std::array<std::int64_t, 3> x, y; // subpixels
  std::array<float, 3> z;           // 1/d as the kernel computes it (float)
};

constexpr int kW = 80, kH = 64;

// Random triangles with vertices on the subpixel grid inside the guard band
// (no clipping), at random view depths: tiny, medium, screen-sized and sliver
// triangles, shared edges (fans) and exact duplicates.
std::vector<HarnessTri> random_tris(std::mt19937_64& rng, float near, float far, std::vector<ExactTri>& exact) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto depth = [&] { return near * 1.01 * std::pow(double(far) / near * 0.98, u(rng)); };
  auto grid = [&](double v) { return std::nearbyint(v * 256.0) / 256.0; };
  int n = 5 + int(u(rng) * 120);
  std::vector<HarnessTri> tris;
  auto vertex = [&](double sx, double sy, double d) {
    sx = grid(std::clamp(sx, -200.0, kW + 200.0));
    sy = grid(std::clamp(sy, -200.0, kH + 200.0));
    float w = float(d);
    return HarnessVertex{float(sx * w), float(sy * w), w, w};
  };
  for (int i = 0; i < n; ++i) {
    double kind = u(rng);
    double cx = -20 + u(rng) * (kW + 40), cy = -20 + u(rng) * (kH + 40);
    double size = kind < 0.3 ? u(rng) * 1.5 : kind < 0.8 ? 2 + u(rng) * 30 : 40 + u(rng) * 200;
    HarnessTri t;
    for (int k = 0; k < 3; ++k)
      t.v[k] = vertex(cx + size * (u(rng) - 0.5), cy + size * (u(rng) - 0.5), depth());
    if (kind > 0.95) // sliver: third vertex near the first edge
      t.v[2] = vertex((t.v[0].X / t.v[0].W + t.v[1].X / t.v[1].W) / 2 + 0.01,
                      (t.v[0].Y / t.v[0].W + t.v[1].Y / t.v[1].W) / 2, depth());
    tris.push_back(t);
    if (u(rng) < 0.15 && tris.size() > 0) // shares an edge with it (the other side)
      tris.push_back({{t.v[1], t.v[0], vertex(cx + size * (u(rng) - 0.5), cy + size * (u(rng) - 0.5), depth())}});
    if (u(rng) < 0.05) // exact duplicate (equal depth everywhere: the lower id wins)
      tris.push_back(t);
  }
  for (const HarnessTri& t : tris) {
    ExactTri e;
    for (int k = 0; k < 3; ++k) {
      float sx = t.v[k].X / t.v[k].W, sy = t.v[k].Y / t.v[k].W;
      e.x[k] = std::int64_t(std::nearbyint(double(sx) * 256.0));
      e.y[k] = std::int64_t(std::nearbyint(double(sy) * 256.0));
      e.z[k] = 1.0f / t.v[k].W;
    }
    exact.push_back(e);
  }
  return tris;
}

// Exact interpolated z at sample (sx, sy) of a covering triangle, from the
// edge functions of the snapped vertices (barycentrics in sample space).
double exact_z(const ExactTri& t, int sx, int sy) {
  std::int64_t px = std::int64_t(sx) * 256 + 128, py = std::int64_t(sy) * 256 + 128;
  double e[3], sum = 0, z = 0;
  for (int i = 0; i < 3; ++i) {
    int a = (i + 1) % 3, b = (i + 2) % 3; // edge opposite vertex i
    e[i] = double((t.x[b] - t.x[a]) * (py - t.y[a]) - (t.y[b] - t.y[a]) * (px - t.x[a]));
  }
  for (int i = 0; i < 3; ++i)
    sum += e[i];
  for (int i = 0; i < 3; ++i)
    z += e[i] / sum * double(t.z[i]);
  return z;
}

bool same_vertices(const HarnessTri& a, const HarnessTri& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(Differential, RandomTrianglesCoverageAndDepthVsExactReference) {
  Clock clock(budget_seconds(30));
  std::uint64_t seed = first_seed();
  int rounds = 0;
  std::uint64_t samples_checked = 0, depth_checked = 0;
  struct Range {
    float near, far;
  };
  const Range ranges[] = {{1e-3f, 1e3f}, {0.1f, 100.0f}, {1e-4f, 1.0f}, {1.0f, 1e6f}, {0.5f, 0.6f}};
  while (clock.running() || rounds < 3) {
    std::mt19937_64 rng(seed);
    Range r = ranges[seed % 5];
    std::vector<ExactTri> exact;
    std::vector<HarnessTri> tris = random_tris(rng, r.near, r.far, exact);
    HarnessOptions o;
    o.width = kW;
    o.height = kH;
    o.orthographic = false;
    o.near = r.near;
    o.far = r.far;
    HarnessResult cov = run_raster(tris, RasterMode::coverage_count, o);
    HarnessResult vis = run_raster(tris, RasterMode::visibility, o);
    ASSERT_EQ(cov.counters.clipped, 0u) << "seed " << seed;
    std::uint64_t fragments = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        std::uint32_t want = 0;
        double best = -1;
        for (std::size_t i = 0; i < exact.size(); ++i) {
          SnappedTri st{exact[i].x, exact[i].y};
          if (ref_covers(st, x, y)) {
            ++want;
            best = std::max(best, exact_z(exact[i], x, y));
          }
        }
        fragments += want;
        ASSERT_EQ(cov.at(x, y), want) << "seed " << seed << " coverage at " << x << "," << y;
        std::uint64_t key = vis.key(x, y);
        if (want == 0) {
          ASSERT_EQ(key, CLR_KEY_CLEAR) << "seed " << seed << " at " << x << "," << y;
          continue;
        }
        ASSERT_NE(key, CLR_KEY_CLEAR) << "seed " << seed << " at " << x << "," << y;
        std::uint32_t id = std::uint32_t(key) & CLR_KEY_ID_MASK,
                      hi = std::uint32_t(key >> 32); // low word: id | back-face bit
        ASSERT_LT(id, exact.size());
        SnappedTri st{exact[id].x, exact[id].y};
        ASSERT_TRUE(ref_covers(st, x, y))
            << "seed " << seed << ": winner " << id << " does not cover " << x << "," << y;
        std::uint32_t zbits = ~hi;
        float z;
        std::memcpy(&z, &zbits, 4);
        double ze = exact_z(exact[id], x, y);
        ASSERT_NEAR(z, ze, 1e-6 * ze) << "seed " << seed << " depth of " << id << " at " << x << "," << y;
        ASSERT_GE(ze, best - 2e-6 * best)
            << "seed " << seed << ": " << id << " is not the nearest at " << x << "," << y;
        for (std::uint32_t j = 0; j < id; ++j)
          ASSERT_FALSE(same_vertices(tris[j], tris[id]) && ref_covers(SnappedTri{exact[j].x, exact[j].y}, x, y))
              << "seed " << seed << ": duplicate " << id << " won over the lower id " << j;
        ++depth_checked;
      }
    EXPECT_EQ(cov.counters.fragments, fragments) << "seed " << seed;
    samples_checked += kW * kH;
    ++rounds;
    ++seed;
  }
  RecordProperty("rounds", rounds);
  std::cout << "  " << rounds << " rounds, " << samples_checked << " samples, " << depth_checked
            << " depth keys checked\n";
}

// ---------------------------------------------------------------- scene level

TEST(Differential, RandomSoupsThroughTheVertexStageVsRayCast) {
  Clock clock(budget_seconds(30));
  std::uint64_t seed = first_seed() + 1000000;
  int rounds = 0, ids_checked = 0;
  while (clock.running() || rounds < 3) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Scene s = empty_scene(64 + int(32 * (u(rng) + 1)), 48 + int(16 * (u(rng) + 1)));
    double dist = std::pow(10.0, 1.5 * u(rng)); // 0.03 .. 30
    s.camera.eye = glm::dvec3(u(rng), u(rng), u(rng)) * 3.0 * dist + glm::dvec3(0, 0, dist);
    s.camera.target = glm::dvec3(u(rng), u(rng), u(rng)) * 0.3 * dist;
    s.camera.up = glm::normalize(glm::dvec3(0.3 * u(rng), 1, 0.3 * u(rng)));
    s.camera.fov_y_deg = 30 + 40 * (u(rng) + 1);
    s.camera.near = dist * 0.01;
    s.camera.far = dist * 100;
    Mesh m;
    m.source = "test:soup";
    int n = 10 + int(60 * (u(rng) + 1));
    for (int i = 0; i < n; ++i) {
      glm::dvec3 c = glm::dvec3(u(rng), u(rng), u(rng)) * dist;
      double size = dist * std::pow(10.0, u(rng) - 0.3);
      for (int k = 0; k < 3; ++k) {
        m.positions.push_back(glm::vec3(c + glm::dvec3(u(rng), u(rng), u(rng)) * size));
        m.normals.push_back(glm::vec3(0.0f));
      }
      m.triangles.push_back({3 * i, 3 * i + 1, 3 * i + 2});
    }
    m.tri_material.assign(m.triangles.size(), 0);
    add_object(s, m, 0);
    s.objects[0].cull = (seed % 2) ? Cull::none : Cull::back;
    SceneCoverage c = scene_coverage(s);
    RayReference ref = ray_reference(s);
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x) {
        const RayCount& r = ref.at(x, y);
        if (!r.ambiguous) {
          ASSERT_EQ(c.at(x, y), std::uint32_t(r.front + r.back)) << "seed " << seed << " at " << x << "," << y;
        }
      }
    // Depth order: the triangle-id AOV against the nearest ray hit (double).
    RenderResult ids = render_float(s, "triangle-id");
    glm::dmat4 view = look_at(s.camera.eye, s.camera.target, s.camera.up);
    double t = std::tan(glm::radians(s.camera.fov_y_deg) / 2), aspect = double(s.image.width) / s.image.height;
    for (int y = 0; y < s.image.height; ++y)
      for (int x = 0; x < s.image.width; ++x) {
        if (ref.at(x, y).ambiguous)
          continue;
        // View-space ray through sample position (px, py) and the hit depth of
        // a triangle's plane along it.
        auto ray = [&](double px, double py) {
          return glm::dvec3((px / s.image.width * 2 - 1) * t * aspect, (1 - py / s.image.height * 2) * t, -1);
        };
        struct Hit {
          double d = 1e300, slack = 0;
          long id = -1;
        };
        Hit nearest, second;
        for (std::size_t i = 0; i < m.triangles.size(); ++i) {
          glm::dvec3 p[3];
          for (int k = 0; k < 3; ++k)
            p[k] = glm::dvec3(view * glm::dvec4(glm::dvec3(m.positions[m.triangles[i][k]]), 1.0));
          glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
          auto plane_depth = [&](glm::dvec3 dir) { return glm::dot(n, p[0]) / glm::dot(n, dir); };
          glm::dvec3 dir = ray(x + 0.5, y + 0.5);
          double denom = glm::dot(n, dir);
          if (denom == 0)
            continue;
          double d = plane_depth(dir);
          glm::dvec3 h = dir * d;
          bool inside = true;
          for (int k = 0; k < 3; ++k)
            inside &= glm::dot(glm::cross(p[(k + 1) % 3] - p[k], h - p[k]), n) > 0;
          bool front = denom < 0;
          if (!inside || d < s.camera.near || d > s.camera.far || (!front && s.objects[0].cull == Cull::back))
            continue;
          // How far the depth at this sample can move when the vertices snap
          // (<= 1/512 sample) and the float pipeline rounds (~1e-6 relative).
          constexpr double kSnap = 2.0 / 256.0;
          double slack = std::abs(plane_depth(ray(x + 0.5 + kSnap, y + 0.5)) - d) +
                         std::abs(plane_depth(ray(x + 0.5, y + 0.5 + kSnap)) - d) + 1e-5 * d;
          Hit hit{d, slack, long(i)};
          if (d < nearest.d) {
            second = nearest;
            nearest = hit;
          } else if (d < second.d) {
            second = hit;
          }
        }
        long got = decode_triangle_id(ids, x, y);
        if (nearest.id < 0) {
          ASSERT_EQ(got, -1) << "seed " << seed << " at " << x << "," << y;
          continue;
        }
        if (second.d - nearest.d <= nearest.slack + second.slack)
          continue; // a near tie (or an intersection line) within snapping: either may win
        ASSERT_EQ(got, nearest.id) << "seed " << seed << " at " << x << "," << y << " depth " << nearest.d << " next "
                                   << second.d << " (slack " << nearest.slack + second.slack << ")";
        ++ids_checked;
      }
    ++rounds;
    ++seed;
  }
  RecordProperty("rounds", rounds);
  std::cout << "  " << rounds << " rounds, " << ids_checked << " triangle ids checked\n";
  EXPECT_GT(ids_checked, 100);
}

} // namespace
} // namespace clr::test
