// Wavefront MTL material files (scene-format.md, "meshes"): a file in, its
// materials out, or a one-line SceneError naming the file and line.
#pragma once

#include "scene/read_limits.hpp"
#include "scene/scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace clr {

// Reads and validates one MTL file; material names as written (not prefixed).
// Absent keys take the contract's defaults (ka defaults to kd); Tr = 1 - d, and
// `d` wins when a material has both. `label` names the file in messages.
std::vector<Material> load_mtl(const std::filesystem::path& file, const std::string& label,
                               const ReadLimits& limits = {});

// The same for MTL text already read.
std::vector<Material> parse_mtl(std::string_view text, const std::string& label);

} // namespace clr
