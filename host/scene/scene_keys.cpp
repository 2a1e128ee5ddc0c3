// The key tables. Ranges follow the contract; where it leaves a bound open,
// docs/scene-format-extensions.md gives the one chosen here.
#include "scene/scene_keys.hpp"

#include "scene/primitives.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <stdexcept>

namespace clr::scene_keys {
namespace {

namespace jr = json_reader;
using K = jr::ValueKind;

constexpr double max_side = 16384;

const jr::Range any = {};
const jr::Range unit = jr::closed(0, 1);
const jr::Range non_negative = jr::at_least(0);
const jr::Range positive = jr::above(0);

constexpr KeySpec vector3(std::string_view name) {
  return {name, K::numbers, {}, 3};
}

const KeySpec root_keys[] = {{"format", K::text},      {"image", K::object}, {"camera", K::object},
                             {"materials", K::object}, {"lights", K::array}, {"objects", K::array},
                             {"render", K::object}};

const KeySpec image_keys[] = {{"width", K::integer, jr::closed(1, max_side)},
                              {"height", K::integer, jr::closed(1, max_side)},
                              {"background", K::colour, non_negative}};

const KeySpec camera_keys[] = {vector3("eye"),
                               vector3("target"),
                               vector3("up"),
                               {"projection", K::text},
                               {"fov_y", K::number, jr::open(0, 180)},
                               {"height", K::number, positive},
                               {"near", K::number, positive},
                               {"far", K::number, positive}};

const KeySpec render_keys[] = {{"reflection", K::text},
                               {"transparency", K::object},
                               {"samples", K::integer, jr::closed(INT_MIN, INT_MAX)}, // one of 1, 4, 16
                               {"perspective_correct", K::boolean}};

const KeySpec transparency_keys[] = {{"method", K::text}, {"max_layers", K::integer, jr::closed(1, 256)}};

const KeySpec material_keys[] = {{"ka", K::colour, unit}, {"kd", K::colour, unit},         {"ks", K::colour, unit},
                                 {"ke", K::colour, unit}, {"ns", K::number, non_negative}, {"alpha", K::number, unit}};

// Lights: one entry per key, and the keys of each type by name.
const KeySpec light_keys[] = {{"type", K::text},
                              {"color", K::colour, non_negative},
                              {"intensity", K::number, non_negative},
                              vector3("position"),
                              vector3("direction"),
                              {"cutoff", K::number, jr::left_open(0, 90)},
                              {"exponent", K::number, non_negative},
                              {"attenuation", K::numbers, non_negative, 3},
                              {"shadow", K::object},
                              {"area", K::object}};

const KeySpec& light_key(std::string_view name) {
  for (const KeySpec& k : light_keys)
    if (k.name == name)
      return k;
  throw std::logic_error("no light key " + std::string(name));
}

template <std::size_t N> std::array<KeySpec, N> light_subset(const std::array<std::string_view, N>& names) {
  std::array<KeySpec, N> out;
  for (std::size_t i = 0; i < N; ++i)
    out[i] = light_key(names[i]);
  return out;
}

const auto ambient_keys = light_subset<3>({"type", "color", "intensity"});
const auto point_keys = light_subset<7>({"type", "color", "intensity", "position", "attenuation", "shadow", "area"});
const auto directional_keys = light_subset<5>({"type", "color", "intensity", "direction", "shadow"});

const KeySpec shadow_keys[] = {{"method", K::text},
                               {"resolution", K::integer, jr::closed(16, 16384)},
                               {"bias", K::number, non_negative},
                               {"pcf", K::integer, jr::closed(1, 32)},
                               {"plane", K::numbers, any, 4},
                               {"area", K::object}};

const KeySpec area_keys[] = {{"size", K::numbers, positive, 2}, {"samples", K::integer, jr::closed(1, 256)}};

const KeySpec transform_keys[] = {vector3("translate"),
                                  {"rotate", K::numbers, any, 4},
                                  {"scale", K::number_or_numbers, any, 3},
                                  {"matrix", K::numbers, any, 16}};

// Objects: their own keys, then the parameters of their primitive.
constexpr std::size_t object_key_count = 8;
constexpr std::array<KeySpec, object_key_count> object_keys = {{{"mesh", K::text},
                                                                {"primitive", K::text},
                                                                {"material", K::text},
                                                                {"transform", K::object},
                                                                {"shading", K::text},
                                                                {"normals", K::text},
                                                                {"cull", K::text},
                                                                {"casts_shadows", K::boolean}}};

constexpr KeySpec segments(int min) {
  return {"segments", K::integer, jr::Range{double(min), double(primitive_defaults::max_segments)}};
}
constexpr KeySpec rings(int min) {
  return {"rings", K::integer, jr::Range{double(min), double(primitive_defaults::max_segments)}};
}

template <std::size_t N> constexpr std::array<KeySpec, object_key_count + N> with_parameters(std::array<KeySpec, N> p) {
  std::array<KeySpec, object_key_count + N> out;
  std::copy(object_keys.begin(), object_keys.end(), out.begin());
  std::copy(p.begin(), p.end(), out.begin() + object_key_count);
  return out;
}

const auto plane_keys = with_parameters<1>({{{"size", K::number_or_numbers, positive, 2}}});
const auto cube_keys = with_parameters<1>({{{"size", K::number_or_numbers, positive, 3}}});
const auto sphere_keys = with_parameters<3>({{{"radius", K::number, positive}, segments(3), rings(2)}});
const auto torus_keys =
    with_parameters<4>({{{"radius", K::number, positive}, {"tube", K::number, positive}, segments(3), rings(3)}});
const auto cylinder_keys =
    with_parameters<3>({{{"radius", K::number, positive}, {"height", K::number, positive}, segments(3)}});

const KeySpec all_parameters[] = {{"size", K::number_or_numbers, positive, 3},
                                  {"radius", K::number, positive},
                                  {"tube", K::number, positive},
                                  {"height", K::number, positive},
                                  segments(3),
                                  rings(2)};

// The key table of a named light type or primitive kind.
struct NamedKeys {
  std::string_view name;
  Section section;
};

const NamedKeys light_types[] = {{"ambient", {"lights[] ambient", ambient_keys}},
                                 {"point", {"lights[] point", point_keys}},
                                 {"directional", {"lights[] directional", directional_keys}},
                                 {"spot", {"lights[] spot", light_keys}}};
const NamedKeys object_kinds[] = {
    {"mesh", {"objects[] mesh", object_keys}},  {"plane", {"objects[] plane", plane_keys}},
    {"cube", {"objects[] cube", cube_keys}},    {"sphere", {"objects[] sphere", sphere_keys}},
    {"torus", {"objects[] torus", torus_keys}}, {"cylinder", {"objects[] cylinder", cylinder_keys}}};

std::span<const KeySpec> find(std::span<const NamedKeys> table, std::string_view name,
                              std::span<const KeySpec> fallback) {
  for (const NamedKeys& n : table)
    if (n.name == name)
      return n.section.keys;
  return fallback;
}

} // namespace

const std::span<const KeySpec> root = root_keys, image = image_keys, camera = camera_keys, render = render_keys,
                               transparency = transparency_keys, material = material_keys, transform = transform_keys,
                               shadow = shadow_keys, area = area_keys, any_light = light_keys,
                               any_primitive_parameter = all_parameters;

std::span<const KeySpec> light(std::string_view type) {
  return find(light_types, type, light_keys);
}

std::span<const KeySpec> object(std::string_view kind) {
  return find(object_kinds, kind, object_keys);
}

std::vector<std::string_view> primitive_parameters(std::string_view kind) {
  std::vector<std::string_view> out;
  for (const KeySpec& k : object(kind).subspan(object_key_count))
    out.push_back(k.name);
  return out;
}

const std::vector<Section>& sections() {
  static const std::vector<Section> all = [] {
    std::vector<Section> out = {{"root", root},
                                {"image", image},
                                {"camera", camera},
                                {"render", render},
                                {"render.transparency", transparency},
                                {"materials.*", material}};
    for (const NamedKeys& n : light_types)
      out.push_back(n.section);
    out.insert(out.end(), {{"lights[].shadow", shadow}, {"lights[].area", area}});
    for (const NamedKeys& n : object_kinds)
      out.push_back(n.section);
    out.push_back({"objects[].transform", transform});
    return out;
  }();
  return all;
}

} // namespace clr::scene_keys
