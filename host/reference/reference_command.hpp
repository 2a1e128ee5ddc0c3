// `clraster reference SCENE -o OUT`: loads a scene file, renders the exact
// reference image (or an AOV) and writes it (8-bit PNG = round(255 *
// clamp(c, 0, 1)), no gamma unless srgb; EXR keeps floats), through a
// temporary file renamed at the end. The CLI parses arguments and calls this.
#pragma once

#include "clraster/clraster.hpp"

#include "reference/reference_renderer.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace clr {

struct ReferenceCommandOptions {
  ref::ReferenceOptions render;
  std::vector<std::string> overrides; // "json.path=value", applied before validation
  bool srgb = false;                  // sRGB-encode 8-bit outputs
  ReadLimits read_limits;             // --max-scene-size, --max-mesh-size, --max-material-size
};

// Returns 0 after writing `out_path` and printing one summary line to `out`
// (scene warnings go to `err`, one per line); on any error prints one line
// "clraster reference: <reason>" to `err`, writes nothing and returns 1.
int run_reference_command(const std::filesystem::path& scene_path, const std::filesystem::path& out_path,
                          const ReferenceCommandOptions& options);
int run_reference_command(const std::filesystem::path& scene_path, const std::filesystem::path& out_path,
                          const ReferenceCommandOptions& options, std::ostream& out, std::ostream& err);

} // namespace clr
