// Google Benchmark cases per pipeline stage and per whole frame.
//
// Every iteration renders one frame with clr::Renderer::render_frame() and
// reports, as the iteration's manual time, the device time (OpenCL profiling
// events, RenderStats::stages) of one stage: vertex, vertex_light,
// face_light, setup, bin, raster, shade, output, the shadow-map, shadow
// volume and planar passes, and the transparency passes (setup, insert,
// resolve / sort, blend / accumulate, composite), whichever the scene's plan
// runs. Stages named "shadow map: light N" etc. are summed per kind. The
// whole-frame case reports the frame's wall time (enqueue to read-back) and
// its summed device time as a counter.
//
// Rates: triangles/s (input triangles) for the geometry stages and shadow
// passes, pixels/s (output pixels) for the per-pixel ones.
//
// Shadow maps are built once per prepared scene and reused while it is
// unchanged, so the shadow-map case prepares the scene again before each
// frame (untimed: only the device time of the shadow-map pass is reported).
//
// Scenes: scenes/default.json and, when ../shared/models exists, the bunny
// scenes of ../shared/bench-scenes (Phong; shadow maps; transparency).
// Frames per case: CLRASTER_BENCH_FRAMES (default 10); warm-up: 2 frames.
//   ./build/rel/clraster_bench --benchmark_filter='bunny-phong'
#include "clraster/clraster.hpp"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct BenchScene {
  std::string name;
  fs::path file;
  bool needs_models = false;
};

const std::vector<BenchScene>& bench_scenes() {
  static const std::vector<BenchScene> scenes = {
      {"default", fs::path(CLRASTER_SOURCE_DIR) / "scenes" / "default.json", false},
      {"bunny-phong", fs::path(CLRASTER_SHARED_DIR) / "bench-scenes" / "bunny-phong.json", true},
      {"bunny-shadow", fs::path(CLRASTER_SHARED_DIR) / "bench-scenes" / "bunny-shadow.json", true},
      {"glass", fs::path(CLRASTER_SHARED_DIR) / "bench-scenes" / "glass.json", true},
  };
  return scenes;
}

bool have_models() {
  return fs::exists(fs::path(CLRASTER_SHARED_DIR) / "models" / "stanford-bunny.obj");
}

int frames_per_case() {
  const char* env = std::getenv("CLRASTER_BENCH_FRAMES");
  int n = env ? std::atoi(env) : 0;
  return n > 0 ? n : 10;
}

// One prepared renderer per scene, shared by that scene's cases.
struct Prepared {
  clr::Scene scene;
  std::unique_ptr<clr::Renderer> renderer;
  std::vector<std::string> stage_kinds; // in first-frame order, shadow passes included
  std::uint64_t triangles = 0, pixels = 0;
};

// "shadow map: light 2" -> "shadow map"; other names unchanged.
std::string stage_kind(const std::string& stage) {
  return stage.substr(0, stage.find(':'));
}

bool per_pixel(const std::string& kind) {
  return kind == "raster" || kind == "shade" || kind == "output" || kind == "clear" ||
         kind.rfind("transparency", 0) == 0;
}

bool rebuilt_once(const std::string& kind) {
  return kind == "shadow map";
}

double stage_ms(const clr::RenderStats& st, const std::string& kind) {
  double ms = 0;
  for (const clr::StageTime& s : st.stages)
    if (stage_kind(s.stage) == kind)
      ms += s.ms;
  return ms;
}

Prepared& prepared(const BenchScene& b) {
  static std::map<std::string, std::unique_ptr<Prepared>> all;
  std::unique_ptr<Prepared>& p = all[b.name];
  if (p)
    return *p;
  p = std::make_unique<Prepared>();
  p->scene = clr::load_scene_file(b.file);
  clr::RenderOptions o;
  o.format = clr::OutputFormat::rgb8;
  p->renderer = std::make_unique<clr::Renderer>(o);
  p->renderer->prepare(p->scene);
  for (int i = 0; i < 2; ++i) { // warm-up; the first frame also builds the shadow maps
    p->renderer->render_frame();
    for (const clr::StageTime& s : p->renderer->stats().stages) {
      std::string kind = stage_kind(s.stage);
      bool seen = false;
      for (const std::string& k : p->stage_kinds)
        seen |= k == kind;
      if (!seen)
        p->stage_kinds.push_back(kind);
    }
  }
  p->triangles = p->renderer->stats().counters.triangles_in;
  p->pixels = std::uint64_t(p->scene.image.width) * std::uint64_t(p->scene.image.height);
  return *p;
}

void set_rates(benchmark::State& state, const Prepared& p, bool pixels) {
  state.counters["triangles"] = double(p.triangles);
  state.counters["pixels"] = double(p.pixels);
  std::uint64_t items = pixels ? p.pixels : p.triangles;
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(items));
  state.SetLabel(pixels ? "items = pixels" : "items = triangles");
}

void bench_stage(benchmark::State& state, const BenchScene* b, std::string kind) {
  Prepared& p = prepared(*b);
  for (auto _ : state) {
    if (rebuilt_once(kind))
      p.renderer->prepare(p.scene); // untimed: only the pass's device time counts
    p.renderer->render_frame();
    state.SetIterationTime(stage_ms(p.renderer->stats(), kind) * 1e-3);
  }
  set_rates(state, p, per_pixel(kind));
}

void bench_frame(benchmark::State& state, const BenchScene* b) {
  Prepared& p = prepared(*b);
  double device_ms = 0;
  for (auto _ : state) {
    p.renderer->render_frame();
    state.SetIterationTime(p.renderer->stats().frame_wall_ms * 1e-3);
    device_ms += p.renderer->stats().frame_device_ms;
  }
  set_rates(state, p, true);
  state.counters["device_ms"] = device_ms / double(std::max<benchmark::IterationCount>(state.iterations(), 1));
  state.counters["triangles_per_s"] =
      benchmark::Counter(double(p.triangles) * double(state.iterations()), benchmark::Counter::kIsRate);
}

void skipped(benchmark::State& state, std::string why) {
  for (auto _ : state)
    break;
  state.SkipWithError(why.c_str());
}

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  int frames = frames_per_case();
  for (const BenchScene& b : bench_scenes()) {
    if (b.needs_models && !have_models()) {
      std::fprintf(stderr, "clraster_bench: %s skipped: ../shared/models is absent\n", b.name.c_str());
      benchmark::RegisterBenchmark(("frame/" + b.name).c_str(), skipped,
                                   std::string("skipped: ../shared/models is absent"))
          ->Iterations(1);
      continue;
    }
    Prepared* p = nullptr;
    try {
      p = &prepared(b);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "clraster_bench: %s: %s\n", b.name.c_str(), e.what());
      benchmark::RegisterBenchmark(("frame/" + b.name).c_str(), skipped, std::string(e.what()))->Iterations(1);
      continue;
    }
    benchmark::RegisterBenchmark(("frame/" + b.name).c_str(), bench_frame, &b)
        ->UseManualTime()
        ->Iterations(frames)
        ->Unit(benchmark::kMillisecond);
    for (const std::string& kind : p->stage_kinds) {
      std::string name = "stage/" + b.name + "/" + kind;
      std::replace(name.begin(), name.end(), ' ', '_'); // "shadow map" -> shadow_map (filters)
      benchmark::RegisterBenchmark(name.c_str(), bench_stage, &b, kind)
          ->UseManualTime()
          ->Iterations(frames)
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
