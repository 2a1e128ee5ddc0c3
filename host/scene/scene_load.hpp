// Scene loading from a parsed JSON document (the library's internal entry
// points; the public ones, from a file or from text, are in clraster.hpp).
// Errors are clr::SceneError with file, JSON path and reason.
#pragma once

#include "clraster/clraster.hpp" // load_scene_file, load_scene_text

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace clr {

// Validates JSON already in memory; relative mesh paths resolve against
// `base_dir`; `file_label` names the source in error messages.
Scene load_scene_json(const nlohmann::json& doc, const std::filesystem::path& base_dir, const std::string& file_label,
                      const ReadLimits& limits = {});

// Applies one "path=value" override to `doc` (value parsed as JSON, else as a string).
void apply_override(nlohmann::json& doc, const std::string& assignment, const std::string& file_label);

} // namespace clr
