#include "cli/bench_command.hpp"

#include "render/quality_preset.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

namespace clr::cli {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// Camera for frame i of an orbit: the eye turns around the target's vertical axis.
clr::Camera orbit_camera(const clr::Camera& base, int i, int frames) {
  clr::Camera c = base;
  double angle = 2.0 * 3.14159265358979 * double(i) / double(std::max(frames, 1));
  glm::dvec3 d = base.eye - base.target;
  c.eye = base.target +
          glm::dvec3(d.x * std::cos(angle) - d.z * std::sin(angle), d.y, d.x * std::sin(angle) + d.z * std::cos(angle));
  return c;
}

} // namespace

int run_bench(const BenchArgs& a) {
  clr::Scene scene = clr::load_scene_file(a.scene, a.overrides, a.read_limits);
  if (!a.quality.empty())
    clr::apply_quality_preset(scene, a.quality);
  clr::RenderOptions options;
  options.device = a.device;
  options.memory_limit = a.memory_limit;
  options.lanes = a.lanes;
  options.tile_height = a.tile_height;
  clr::Renderer renderer(options);
  auto t0 = std::chrono::steady_clock::now();
  renderer.prepare(scene);
  double prepare_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::vector<double> wall, device;
  std::map<std::string, std::vector<double>> per_stage;
  std::vector<std::string> stage_order;
  std::map<std::string, std::vector<double>> per_part;        // "stage\npart" -> ms per frame
  std::map<std::string, std::vector<std::string>> part_order; // stage -> its parts in order
  double first_frame_ms = 0;
  for (int i = 0; i < a.warmup + a.frames; ++i) {
    clr::Camera cam = a.orbit ? orbit_camera(scene.camera, i, a.frames) : scene.camera;
    clr::Renderer::FrameOptions frame;
    frame.image = i + 1 == a.warmup + a.frames; // like an on-screen frame loop: read back only the last
    frame.rebuild_shadow_maps = a.rebuild_shadow_maps;
    renderer.render_frame(&cam, frame);
    const clr::RenderStats& st = renderer.stats();
    if (i == 0)
      first_frame_ms = st.frame_wall_ms;
    if (i < a.warmup)
      continue;
    wall.push_back(st.frame_wall_ms);
    device.push_back(st.frame_device_ms);
    for (const clr::StageTime& s : st.stages) {
      if (!per_stage.count(s.stage))
        stage_order.push_back(s.stage);
      per_stage[s.stage].push_back(s.ms);
      for (const clr::StageTime& part : s.parts) {
        std::vector<std::string>& order = part_order[s.stage];
        if (std::find(order.begin(), order.end(), part.stage) == order.end())
          order.push_back(part.stage);
        per_part[s.stage + "\n" + part.stage].push_back(part.ms);
      }
    }
  }
  const clr::RenderStats& st = renderer.stats();
  std::printf("scene: %s  %dx%d  %d samples  %llu triangles\n", a.scene.c_str(), scene.image.width, scene.image.height,
              scene.render.samples, static_cast<unsigned long long>(st.counters.triangles_in));
  std::printf("device: %s; %u lanes\n", st.device.c_str(), unsigned(st.lanes));
  std::printf("compile: %.1f ms (%d built, %d from disk cache); prepare %.1f ms; first frame %.1f ms\n",
              st.compile.compile_ms, st.compile.built_from_source, st.compile.loaded_from_disk, prepare_ms,
              first_frame_ms);
  auto mm = [](const std::vector<double>& v) {
    return std::make_pair(*std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()));
  };
  auto [wmin, wmax] = mm(wall);
  std::printf("frames: %d (warm-up %d)%s: median %.2f ms/frame wall (min %.2f, max %.2f), device %.2f ms\n", a.frames,
              a.warmup, a.orbit ? ", orbiting" : "", median(wall), wmin, wmax, median(device));
  for (const std::string& name : stage_order) {
    auto [smin, smax] = mm(per_stage[name]);
    std::printf("  %-14s median %8.3f ms  (min %.3f, max %.3f)\n", name.c_str(), median(per_stage[name]), smin, smax);
    // The kernels of a scoped stage, worded so that "median N ms" parsers of
    // the stage lines (bench/*.py) do not count them twice.
    for (const std::string& part : part_order[name]) {
      const std::vector<double>& v = per_part[name + "\n" + part];
      auto [pmin, pmax] = mm(v);
      std::printf("      %-12s %8.3f ms median  (min %.3f, max %.3f)\n", part.c_str(), median(v), pmin, pmax);
    }
  }
  return 0;
}

} // namespace clr::cli
