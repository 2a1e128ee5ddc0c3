// A model file rendered without a scene file (`clraster render model.glb`):
// the scene document that imports it whole, with the file's first camera or
// one that frames its bounding box, and the file's lights or a default rig
// (docs/scene-format-extensions.md, "Model files rendered directly").
#pragma once

#include "scene/read_limits.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace clr {

// The clraster-scene/1 document for model `file` (`label` names it in
// messages); relative paths in it resolve against the file's directory.
// Reads the model once to see its extent, cameras and lights. Throws SceneError.
nlohmann::json model_scene_document(const std::filesystem::path& file, const std::string& label,
                                    const ReadLimits& limits);

} // namespace clr
