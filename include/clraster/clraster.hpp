// clraster: the whole public interface of the renderer library.
//
//   clr::Scene scene = clr::load_scene_file("scenes/default.json");
//   clr::Renderer renderer;                 // first OpenCL CPU device (PoCL)
//   clr::RenderResult image = renderer.render(scene);
//   image.rgb: width*height*3 linear floats, row 0 at the top
//
// Scenes can also be built in memory (host/scene/scene.hpp). A Renderer keeps
// its compiled programs and device buffers between calls; render_frame()
// renders the prepared scene again (optionally from another camera).
#pragma once

#include "cl/launcher.hpp"
#include "cl/program_cache.hpp"
#include "scene/scene.hpp"
#include "scene/scene_load.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace clr {

enum class OutputFormat { float_rgb, rgb8 };

struct RenderOptions {
  std::string device; // "" = CLRASTER_DEVICE or the first CPU device
  std::string aov;    // "" = final colour (see docs/aov.md)
  OutputFormat format = OutputFormat::float_rgb;
  bool srgb = false;                                     // rgb8 only: sRGB-encode
  bool disk_cache = true;                                // program binaries under ProgramCache::default_disk_dir()
  std::size_t oit_memory_cap = std::size_t(2) << 30;     // transparency node pool limit, bytes
  std::filesystem::path cache_dir;                       // overrides the default cache directory
  WorkGroupSizes work_groups = WorkGroupSizes::standard; // see cl/launcher.hpp (for determinism tests)
};

struct RenderResult {
  int width = 0, height = 0;
  std::vector<float> rgb;         // OutputFormat::float_rgb
  std::vector<std::uint8_t> rgb8; // OutputFormat::rgb8
};

struct FrameCounters {
  std::uint64_t triangles_in = 0, culled = 0, outside = 0, clipped = 0;
  std::uint64_t raster_triangles = 0, bin_entries = 0, fragments = 0;
  std::uint64_t oit_stored = 0, oit_dropped = 0; // transparent fragments kept / lost to the memory cap
  std::uint64_t oit_max_list = 0;                // longest transparent list at one sample
  std::uint64_t image_samples = 0;               // width x height x samples per pixel
  std::uint64_t oit_pool_bytes = 0;
};

struct RenderStats {
  std::string device;
  std::string plan;              // FeaturePlan::describe()
  CompileStats compile;          // program builds, apart from render time
  double prepare_ms = 0;         // scene upload and pass creation (host wall time)
  std::vector<StageTime> stages; // device time per stage of the last frame
  double frame_device_ms = 0;    // sum of the stages
  double frame_wall_ms = 0;      // enqueue to read-back of the last frame
  int retries = 0;               // frames re-rendered after a buffer grew
  FrameCounters counters;
  std::string describe() const; // the --stats text
};

class Renderer {
public:
  explicit Renderer(const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  RenderResult render(const Scene& scene); // prepare + render_frame
  void prepare(const Scene& scene);        // upload, plan, compile
  // The prepared scene again. FrameOptions::image false renders the frame into
  // device memory only (no output conversion, no read-back: a frame loop's
  // inner frames); rebuild_shadow_maps forces the shadow-map passes even when
  // nothing they depend on changed (to time them).
  struct FrameOptions {
    bool image = true;
    bool rebuild_shadow_maps = false;
  };
  RenderResult render_frame(const Camera* camera = nullptr);
  RenderResult render_frame(const Camera* camera, const FrameOptions& frame);
  const RenderStats& stats() const;
  std::string device_description() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace clr
