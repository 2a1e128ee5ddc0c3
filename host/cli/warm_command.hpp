// clraster warm SCENE...: fills a program cache ahead of time, by rendering
// each scene once at a small size, so that a later first render of a scene
// with the same feature plan compiles nothing. Without --cache-dir it fills
// the machine's shared cache (ProgramCache::default_shared_dir(), read by
// every user's renders after their own cache), which scripts/setup.sh does for
// the repository's scenes.
#pragma once

#include "clraster/clraster.hpp"

#include <string>
#include <vector>

namespace clr::cli {

struct WarmArgs {
  std::vector<std::string> scenes;
  std::string cache_dir, device;
  clr::ReadLimits read_limits;
};

// One line per scene on stdout; a scene that fails gets one line on stderr
// and the others are still warmed. Returns 0, or 1 when a scene failed.
int run_warm(const WarmArgs& a);

} // namespace clr::cli
