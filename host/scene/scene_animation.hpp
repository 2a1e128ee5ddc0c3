// The scene file's animation (docs/scene-format-extensions.md, "Animation"):
// the root `animation` section (frame range and rate) and the `keys` arrays
// of the camera, the lights and the objects' transforms, plus the camera's
// `orbit`. Read after every other section, into Scene::animation; the scene
// is then moved to time 0.
#pragma once

#include "scene/json_reader.hpp"
#include "scene/scene.hpp"

namespace clr::scene_sections {

void parse_animation(const json_reader::Object& root, Scene& scene);

} // namespace clr::scene_sections
