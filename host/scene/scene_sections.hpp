// The parsers of the scene file's sections (image, camera, render, materials,
// lights, transforms): a JSON node in, the checked scene struct out, every
// key read through its table in scene_keys.hpp. Objects and meshes are the
// SceneBuilder's (scene_builder.hpp), since they share geometry.
#pragma once

#include "scene/json_reader.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/glm.hpp>
#include <string>

namespace clr {
class TextureCache;
}

namespace clr::scene_sections {

namespace jr = json_reader;

Image parse_image(const jr::Node& node);
// width x height x samples within the documented bound (the node names the image).
void check_image_size(const jr::Node& node, const Image& image, const Render& render);
Camera parse_camera(const jr::Node& node);
Render parse_render(const jr::Node& node);
// Texture files resolve against base_dir and are read once through `textures`.
Material parse_material(const jr::Node& node, const std::string& name, const std::filesystem::path& base_dir,
                        TextureCache& textures);
Light parse_light(const jr::Node& node);
glm::dmat4 parse_transform(const jr::Node& node);
glm::dvec3 parse_scale(const jr::Node& node); // a transform's `scale`: a number or 3, none zero

inline double max_abs(const glm::dvec3& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// The unit vector along v, scaled first so huge or tiny components neither
// overflow nor underflow; fails (naming `node`) on a zero vector.
inline glm::dvec3 unit_vector(const jr::Node& node, const glm::dvec3& v) {
  const double m = max_abs(v);
  if (!(m > 0))
    node.fail("has zero length");
  if (!std::isfinite(m))
    node.fail("is too large to normalise");
  const glm::dvec3 s = v / m;
  return s / glm::length(s);
}

} // namespace clr::scene_sections
