// clraster: the whole public interface of the renderer library.
//
//   clr::Scene scene = clr::load_scene_file("scenes/default.json");
//   clr::Renderer renderer;                       // first OpenCL CPU device (PoCL)
//   clr::RenderResult image = renderer.render(scene);
//   // image.rgb: width*height*3 linear floats, row 0 at the top
//   clr::Camera moved = scene.camera;
//   moved.eye.x += 1;
//   image = renderer.render_frame(&moved);        // same scene, no re-upload
//   std::cout << renderer.stats().describe();
//
// A Renderer keeps its compiled programs and device buffers between calls.
// Scenes come from a file, from JSON text, or are built in memory
// (clraster/scene.hpp). Errors are clr::SceneError (the input),
// clr::DeviceError (OpenCL) and clr::MemoryError (over the memory budget, or an
// allocation refused), all clr::Error (clraster/errors.hpp).
// This header and the ones it includes use only the standard library and GLM.
#pragma once

#include "clraster/errors.hpp"
#include "clraster/scene.hpp"
#include "clraster/stats.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace clr {

// ---- scenes ----------------------------------------------------------------

// How much scene loading may read: a size cap per kind of input file, so a
// mistaken path (a disk image, a log) fails at once with a clear message
// instead of filling memory (docs/scene-format-extensions.md, "Reading files").
struct ReadLimits {
  std::uint64_t scene_bytes = std::uint64_t(64) << 20;    // scene JSON files (and scene text): 64 MiB
  std::uint64_t mesh_bytes = std::uint64_t(2) << 30;      // mesh files (OBJ): 2 GiB
  std::uint64_t material_bytes = std::uint64_t(64) << 20; // material files (MTL): 64 MiB
};

// Reads and validates a scene file (docs/scene-format.md). `overrides` are
// "json.path=value" strings (e.g. "render.samples=4",
// "lights[1].shadow.method=volume") applied to the JSON before validation, so
// they are checked like the file itself.
Scene load_scene_file(const std::filesystem::path& path, const std::vector<std::string>& overrides = {},
                      const ReadLimits& limits = {});

// The same from JSON text in memory; relative mesh paths resolve against
// `base_dir`; `label` names the source in error messages.
Scene load_scene_text(const std::string& json_text, const std::filesystem::path& base_dir, const std::string& label,
                      const std::vector<std::string>& overrides = {}, const ReadLimits& limits = {});

// Animated scenes (docs/scene-format-extensions.md, "Animation"). The loaded
// scene is the scene at time 0. scene_at_frame gives the scene at frame
// `frame` (time frame / fps): camera, lights and object transforms from their
// keys; SceneError for a frame outside the declared range, or for a camera
// that has no view there (eye on target, up along the view). A scene without
// an animation section is the same at every frame >= 0.
Scene scene_at_frame(const Scene& scene, int frame);
Scene scene_at_time(const Scene& scene, double time);

// Accuracy presets (docs/accuracy.md), in order of increasing accuracy:
// draft, balanced, exact. apply_quality_preset rewrites the scene's knobs;
// std::invalid_argument for an unknown name.
const std::vector<std::string>& quality_preset_names();
void apply_quality_preset(Scene& scene, std::string_view preset);

// ---- rendering -------------------------------------------------------------

enum class OutputFormat { float_rgb, rgb8 };

// Work-group sizes of the launches whose kernels do not read their group or
// local ids. The images must not depend on them: the determinism tests render
// with each. `standard` is what the bench chose.
enum class WorkGroupSizes { standard, single_item, quadrupled };

struct RenderOptions {
  std::string device; // "" = CLRASTER_DEVICE or the first CPU device; else "platform:device" or a name substring
  std::string aov;    // "" = final colour (see docs/aov.md)
  OutputFormat format = OutputFormat::float_rgb;
  bool srgb = false;                                 // rgb8 only: sRGB-encode
  bool disk_cache = true;                            // compiled programs cached on disk
  std::size_t oit_memory_cap = std::size_t(2) << 30; // transparency node pool limit, bytes
  // Host plus device bytes a render may plan and grow to; 0 = what the device
  // (global memory, largest allocation) and the machine (available memory,
  // RLIMIT_AS) allow, which also bound a larger value. A render over it fails
  // with clr::MemoryError before it allocates, and so does a buffer's growth
  // after an overflow (the node pool's too) that would pass it.
  std::uint64_t memory_limit = 0;
  std::filesystem::path cache_dir; // overrides the default cache directory
  // The read-only cache consulted when cache_dir has no binary: "" =
  // CLRASTER_SHARED_CACHE_DIR or /var/cache/clraster (filled by `clraster
  // warm`); "off" = none.
  std::filesystem::path shared_cache_dir;
  WorkGroupSizes work_groups = WorkGroupSizes::standard; // for determinism tests
  // Rows of a screen tile, 16 or 8 (it is 16 columns wide): a speed knob
  // whose images are bit-identical (tests/ci/tile_size.sh checks it).
  std::uint32_t tile_height = 16;
  // Lanes of the kernels' vectors (samples of a row, vertices or triangles
  // per work-item), 16 or 8, or 0: the width measured fastest for the device
  // (16 on AVX-512 and AVX2 CPUs alike: docs/performance.md). A speed knob:
  // the images are bit-identical (ci.tile_size_lanes renders with both).
  std::uint32_t lanes = 0;
};

struct RenderResult {
  int width = 0, height = 0;
  std::vector<float> rgb;         // OutputFormat::float_rgb: width*height*3, row 0 at the top
  std::vector<std::uint8_t> rgb8; // OutputFormat::rgb8
};

class Renderer {
public:
  explicit Renderer(const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  RenderResult render(const Scene& scene); // prepare + render_frame
  void prepare(const Scene& scene);        // check, plan, compile, upload
  // The prepared scene moved: `scene` is it at another time (scene_at_frame),
  // the same but for its camera, lights and object transforms. Only what
  // changed is planned and uploaded again: a shadow map whose light views
  // did not change is kept, others are rendered again. Any other difference
  // prepares `scene` anew (programs stay compiled in memory).
  void update(const Scene& scene);
  // The prepared scene again, from its own camera or `camera`. FrameOptions::
  // image false renders the frame into device memory only (no output
  // conversion, no read-back: a frame loop's inner frames);
  // rebuild_shadow_maps forces the shadow-map passes even when nothing they
  // depend on changed (to time them).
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
