// Every key of the scene format (shared/docs/scene-format.md), section by
// section, with what it holds and, for numbers, the accepted range. The
// section parsers read keys only through these tables (jr::Object takes
// one), so a key is accepted exactly when it is listed here, and its range
// is stated once; the numeric property test (tests/host/scene) enumerates
// the tables, so a key added later is tested without further work.
#pragma once

#include "scene/json_reader.hpp"

#include <span>
#include <string_view>
#include <vector>

namespace clr::scene_keys {

using json_reader::KeySpec;

struct Section {
  std::string_view name; // "camera", "lights[] spot", "objects[] torus", ...
  std::span<const KeySpec> keys;
};

extern const std::span<const KeySpec> root, image, camera, render, transparency, material, transform, shadow, area;
// Animation: the root section, and one key of the camera, of a light, of an
// object's transform; the camera's orbit.
extern const std::span<const KeySpec> animation, camera_key, orbit, light_key, transform_key;

// The keys of an element of `import` (a model file's scene as objects).
extern const std::span<const KeySpec> import_entry;

// The keys of a light of each type, and of all types (to name a key that
// belongs to another type).
std::span<const KeySpec> light(std::string_view type); // "ambient", "point", "directional", "spot"
extern const std::span<const KeySpec> any_light;

// The keys of an object with a mesh ("mesh") or a primitive ("plane", "cube",
// "sphere", "torus", "cylinder"): the object's own keys and the primitive's
// parameters; and the parameters of all primitives.
std::span<const KeySpec> object(std::string_view kind);
extern const std::span<const KeySpec> any_primitive_parameter;
std::vector<std::string_view> primitive_parameters(std::string_view kind);

// Every section, in the order of the format's description.
const std::vector<Section>& sections();

// The entry of `name` in `keys` (a logic_error if there is none).
const KeySpec& find_key(std::span<const KeySpec> keys, std::string_view name);

} // namespace clr::scene_keys
