// Helpers of the stability suite (tests/stability): the real vertex -> setup ->
// bin -> raster stages run on a whole clr::Scene in coverage-count mode, an
// exact double-precision ray count to compare with, and image checks.
#pragma once

#include "clr_shared.h"
#include "clraster/clraster.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace clr::test {

// How often every sample was covered by the triangles of a scene, after the
// real vertex stage (camera of the scene, its objects' cull modes; back faces
// of cull-back objects culled) and setup (near-plane and guard-band clipping).
struct SceneCoverage {
  int width = 0, height = 0; // samples
  std::uint32_t pitch = 0;
  std::vector<std::uint32_t> counts;
  clr_Counters counters{};
  std::uint32_t at(int x, int y) const { return counts[std::size_t(y) * pitch + std::size_t(x)]; }
  std::uint64_t total() const;
};
SceneCoverage scene_coverage(const Scene& scene);

// The exact answer for one sample from a double-precision ray cast of the
// scene's triangles (world space, the scene's camera, pixel centres at +0.5):
// front- and back-facing hits with view depth in [near, far], counting
// back-facing hits only for objects with cull none. `ambiguous` is set when
// the sample's ray passes within `margin` samples of an edge of a triangle
// (after clipping at the near plane, in sample space), or hits a triangle
// within a relative 1e-6 of the near plane: there the snapped, float result
// may legitimately differ from the exact one.
struct RayCount {
  int front = 0, back = 0;
  bool ambiguous = false;
};
struct RayReference {
  int width = 0, height = 0;
  std::vector<RayCount> counts;
  const RayCount& at(int x, int y) const { return counts[std::size_t(y) * width + std::size_t(x)]; }
  double ambiguous_share() const;
};
RayReference ray_reference(const Scene& scene, double margin = 0.01);

// Float render (RenderOptions::format float_rgb), optionally an AOV.
RenderResult render_float(const Scene& scene, const std::string& aov = "", RenderStats* stats = nullptr);

// Number of non-finite values in an image.
std::size_t count_non_finite(const std::vector<float>& values);

// Triangle id seen through pixel (x, y) in a `triangle-id` AOV image (-1: background).
long decode_triangle_id(const RenderResult& image, int x, int y);

// Runs a shell command; returns its exit status (-1 when it did not exit normally).
int run_command(const std::string& command);

// A private scratch directory for the running test (ctest runs tests in parallel).
std::filesystem::path stability_scratch(const std::string& name = "");

void write_text(const std::filesystem::path& path, const std::string& text);
std::string read_bytes(const std::filesystem::path& path);

} // namespace clr::test
