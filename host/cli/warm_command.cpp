#include "cli/warm_command.hpp"

#include "cl/program_cache.hpp"
#include "image/message_text.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace clr::cli {
namespace {

namespace fs = std::filesystem;

// Small enough to cost nothing to render; the programs and the runtime's
// compiled kernels do not depend on the image size (the work-group sizes are
// fixed per kernel, the grid is rounded up to them).
constexpr int kWarmWidth = 64, kWarmHeight = 36;

fs::path warm_dir(const WarmArgs& a) {
  const fs::path dir = a.cache_dir.empty() ? ProgramCache::default_shared_dir() : fs::path(a.cache_dir);
  if (dir.empty())
    throw std::runtime_error("warm: CLRASTER_SHARED_CACHE_DIR is off and no --cache-dir was given: nothing to fill");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error("warm: cache directory " + path_for_message(dir.string()) + ": " + ec.message());
  // Readable by every user of the machine; written only by whoever warms it.
  fs::permissions(dir,
                  fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                      fs::perms::others_exec,
                  ec);
  return dir;
}

void warm_scene(const std::string& path, const WarmArgs& a, const fs::path& dir) {
  auto t0 = std::chrono::steady_clock::now();
  clr::Scene scene = clr::load_scene_file(path, {}, a.read_limits);
  scene.image.width = kWarmWidth;
  scene.image.height = kWarmHeight;
  clr::RenderOptions options;
  options.device = a.device;
  options.cache_dir = dir;
  options.shared_cache_dir = "off"; // it is the one being filled
  // PNG, what `clraster render` writes by default: its output kernels are the
  // ones compiled into the binaries (an EXR's compile on their first use).
  options.format = clr::OutputFormat::rgb8;
  clr::Renderer renderer(options);
  renderer.render(scene);
  const clr::CompileStats& c = renderer.stats().compile;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("warm: %s: %d programs built, %d already cached, %.1f s\n", path.c_str(), c.built_from_source,
              c.loaded_from_disk, s);
  std::fflush(stdout);
}

} // namespace

int run_warm(const WarmArgs& a) {
  const fs::path dir = warm_dir(a);
  configure_runtime_cache(dir);
  int failed = 0;
  for (const std::string& scene : a.scenes) {
    try {
      warm_scene(scene, a, dir);
    } catch (const std::exception& e) {
      std::cerr << "clraster: warm: " << shorten_for_message(e.what(), kMaxMessageChars) << "\n";
      ++failed;
    }
  }
  std::printf("warm: %zu scenes into %s, %d failed\n", a.scenes.size(), dir.c_str(), failed);
  return failed ? 1 : 0;
}

} // namespace clr::cli
