// How much scene loading may read: a size cap per kind of input file, so a
// mistaken path (a disk image, a log) fails at once with a clear message
// instead of filling memory. Defaults in docs/scene-format-extensions.md
// ("Reading files"); a front end may raise or lower them.
#pragma once

#include <cstdint>

namespace clr {

struct ReadLimits {
  std::uint64_t scene_bytes = std::uint64_t(64) << 20;    // scene JSON files: 64 MiB
  std::uint64_t mesh_bytes = std::uint64_t(2) << 30;      // mesh files (OBJ): 2 GiB
  std::uint64_t material_bytes = std::uint64_t(64) << 20; // material files (MTL): 64 MiB
};

} // namespace clr
