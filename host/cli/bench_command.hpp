// clraster bench SCENE: the frame loop of an interactive viewer (programs and
// buffers reused, shadow maps kept unless --rebuild-shadow-maps, one read-back
// at the end), timed per frame and per stage; prints median/min/max of each.
#pragma once

#include "clraster/clraster.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace clr::cli {

struct BenchArgs {
  std::string scene, device, quality;
  int frames = 10, warmup = 2;
  bool orbit = false;
  bool rebuild_shadow_maps = false;
  std::uint64_t memory_limit = 0;
  std::uint32_t lanes = 0;        // RenderOptions::lanes
  std::uint32_t tile_height = 16; // RenderOptions::tile_height
  clr::ReadLimits read_limits;
  std::vector<std::string> overrides;
};

// Runs the benchmark and prints its report on stdout; returns the exit code.
int run_bench(const BenchArgs& a);

} // namespace clr::cli
