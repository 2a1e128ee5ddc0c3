// Entry points of scene loading: a scene file (or JSON already in memory) in,
// a validated clr::Scene out, every mesh loaded and every normal computed.
// Errors are clr::SceneError with file, JSON path and reason.
#pragma once

#include "scene/read_limits.hpp"
#include "scene/scene.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace clr {

// Reads and validates a scene file. `overrides` are "json.path=value" strings
// (e.g. "render.samples=4", "lights[1].shadow.method=volume") applied to the
// JSON before validation, so they are checked like the file itself. `limits`
// caps the size of the scene, mesh and material files read.
Scene load_scene_file(const std::filesystem::path& path, const std::vector<std::string>& overrides = {},
                      const ReadLimits& limits = {});

// Validates JSON already in memory; relative mesh paths resolve against
// `base_dir`; `file_label` names the source in error messages.
Scene load_scene_json(const nlohmann::json& doc, const std::filesystem::path& base_dir, const std::string& file_label,
                      const ReadLimits& limits = {});

// Applies one "path=value" override to `doc` (value parsed as JSON, else as a string).
void apply_override(nlohmann::json& doc, const std::string& assignment, const std::string& file_label);

} // namespace clr
