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
// `d` wins when a material has both. `label` names the file in messages. A
// texture map whose file fails to load is a warning line in `warnings` (the
// material renders without it: exporters often leave broken paths), or an
// error when `warnings` is null.
std::vector<Material> load_mtl(const std::filesystem::path& file, const std::string& label,
                               const ReadLimits& limits = {}, std::vector<std::string>* warnings = nullptr);

// The same for MTL text already read; texture maps (map_Kd, map_Ks, map_Ke,
// map_d) resolve against `dir`.
std::vector<Material> parse_mtl(std::string_view text, const std::string& label, const std::filesystem::path& dir = {},
                                std::vector<std::string>* warnings = nullptr);

} // namespace clr
