// The key tables. Ranges follow the contract, narrowed where a value would
// not be representable where the kernels use it (value_limits.hpp);
// docs/scene-format-extensions.md gives every bound chosen here.
#include "scene/scene_keys.hpp"

#include "scene/primitives.hpp"
#include "scene/value_limits.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <stdexcept>

namespace clr::scene_keys {
namespace {

namespace jr = json_reader;
using K = jr::ValueKind;

constexpr double kMaxSide = 16384;

namespace vl = value_limits;

const jr::Range any = {};
// Numbers the kernels use as floats: a nonzero value may not underflow.
const jr::Range unit = jr::in_float(jr::closed(0, 1));
const jr::Range non_negative = jr::in_float(jr::closed(0, vl::kMaxFloat));
const jr::Range positive = jr::in_float(jr::left_open(0, vl::kMaxFloat));
const jr::Range radiance = jr::in_float(jr::closed(0, vl::kMaxRadiance));
// World-space coordinates and lengths.
const jr::Range coordinate = jr::closed(-vl::kMaxCoordinate, vl::kMaxCoordinate);
const jr::Range length = jr::in_float(jr::left_open(0, vl::kMaxCoordinate));

KeySpec vector3(std::string_view name, const jr::Range& range = {}) {
  return {name, K::numbers, range, 3};
}

const KeySpec root_keys[] = {{"format", K::text},      {"image", K::object},     {"camera", K::object},
                             {"materials", K::object}, {"lights", K::array},     {"objects", K::array},
                             {"render", K::object},    {"animation", K::object}, {"import", K::array}};

const KeySpec image_keys[] = {{"width", K::integer, jr::closed(1, kMaxSide)},
                              {"height", K::integer, jr::closed(1, kMaxSide)},
                              {"background", K::colour, radiance}};

const KeySpec camera_keys[] = {vector3("eye", coordinate),
                               vector3("target", coordinate),
                               vector3("up"),
                               {"projection", K::text},
                               {"fov_y", K::number, jr::in_float(jr::open(0, 180))},
                               {"height", K::number, length},
                               {"near", K::number, positive},
                               {"far", K::number, positive},
                               {"keys", K::array},
                               {"orbit", K::object}};

const KeySpec render_keys[] = {{"reflection", K::text},
                               {"transparency", K::object},
                               {"samples", K::integer, jr::closed(INT_MIN, INT_MAX)}, // one of 1, 4, 16
                               {"perspective_correct", K::boolean},
                               {"texture_filter", K::text},
                               {"anisotropy", K::integer, jr::closed(INT_MIN, INT_MAX)}}; // one of 2, 4, 8, 16

const KeySpec transparency_keys[] = {{"method", K::text}, {"max_layers", K::integer, jr::closed(1, 256)}};

const KeySpec material_keys[] = {{"ka", K::colour, unit},
                                 {"kd", K::colour, unit},
                                 {"ks", K::colour, unit},
                                 {"ke", K::colour, unit},
                                 {"ns", K::number, non_negative},
                                 {"alpha", K::number, unit},
                                 {"alpha_mode", K::text},
                                 {"alpha_cutoff", K::number, jr::in_float(jr::left_open(0, 1))},
                                 {"map_kd", K::text},
                                 {"map_ks", K::text},
                                 {"map_ke", K::text},
                                 {"map_d", K::text},
                                 {"wrap", K::text},
                                 {"texture_filter", K::text},
                                 {"anisotropy", K::integer, jr::closed(INT_MIN, INT_MAX)}};

// Lights: one entry per key, and the keys of each type by name.
const KeySpec light_keys[] = {{"type", K::text},
                              {"color", K::colour, radiance},
                              {"intensity", K::number, radiance},
                              vector3("position", coordinate),
                              vector3("direction"),
                              {"cutoff", K::number, jr::in_float(jr::left_open(0, 90))},
                              {"exponent", K::number, non_negative},
                              {"attenuation", K::numbers, non_negative, 3},
                              {"shadow", K::object},
                              {"area", K::object},
                              {"keys", K::array}};

template <std::size_t N> std::array<KeySpec, N> light_subset(const std::array<std::string_view, N>& names) {
  std::array<KeySpec, N> out;
  for (std::size_t i = 0; i < N; ++i)
    out[i] = find_key(light_keys, names[i]);
  return out;
}

const auto ambient_keys = light_subset<4>({"type", "color", "intensity", "keys"});
const auto point_keys =
    light_subset<8>({"type", "color", "intensity", "position", "attenuation", "shadow", "area", "keys"});
const auto directional_keys = light_subset<6>({"type", "color", "intensity", "direction", "shadow", "keys"});

const KeySpec shadow_keys[] = {{"method", K::text},
                               {"resolution", K::integer, jr::closed(16, 16384)},
                               {"bias", K::number, jr::in_float(jr::closed(0, vl::kMaxCoordinate))},
                               {"pcf", K::integer, jr::closed(1, 32)},
                               {"plane", K::numbers, any, 4},
                               {"area", K::object}};

const KeySpec area_keys[] = {{"size", K::numbers, length, 2}, {"samples", K::integer, jr::closed(1, 256)}};

const KeySpec transform_keys[] = {
    vector3("translate", coordinate),
    {"rotate", K::numbers, any, 4},
    {"scale", K::number_or_numbers, jr::closed(-vl::kMaxTransformScale, vl::kMaxTransformScale), 3},
    {"matrix", K::numbers, any, 16},
    {"keys", K::array}};

// Animation (docs/scene-format-extensions.md, "Animation"): the frame range
// and rate, and the keys of each animated section, whose values have the
// ranges of the keys they animate.
const KeySpec animation_keys[] = {{"fps", K::number, jr::left_open(0, 1000)},
                                  {"frames", K::numbers, jr::closed(0, 1e7), 2}};
const KeySpec key_time = {"time", K::number, jr::closed(0, 1e9)};
const KeySpec camera_key_keys[] = {key_time, find_key(camera_keys, "eye"), find_key(camera_keys, "target"),
                                   find_key(camera_keys, "up"), find_key(camera_keys, "fov_y")};
const KeySpec orbit_keys[] = {vector3("center", coordinate),
                              {"radius", K::number, length},
                              {"height", K::number, coordinate},
                              {"turns", K::number, jr::closed(-1e6, 1e6)}};
const KeySpec light_key_keys[] = {key_time, find_key(light_keys, "position"), find_key(light_keys, "direction"),
                                  find_key(light_keys, "color"), find_key(light_keys, "intensity")};
const KeySpec transform_key_keys[] = {key_time, find_key(transform_keys, "translate"),
                                      find_key(transform_keys, "rotate"), find_key(transform_keys, "scale")};

// Objects: their own keys, then the parameters of their primitive.
constexpr std::size_t kObjectKeyCount = 8;
constexpr std::array<KeySpec, kObjectKeyCount> kObjectKeys = {{{"mesh", K::text},
                                                               {"primitive", K::text},
                                                               {"material", K::text},
                                                               {"transform", K::object},
                                                               {"shading", K::text},
                                                               {"normals", K::text},
                                                               {"cull", K::text},
                                                               {"casts_shadows", K::boolean}}};

// An import's own keys, then the object settings it gives every object it makes.
const KeySpec import_keys[] = {{"file", K::text},     {"lights", K::boolean},   {"camera", K::boolean},
                               {"material", K::text}, {"transform", K::object}, {"shading", K::text},
                               {"normals", K::text},  {"cull", K::text},        {"casts_shadows", K::boolean}};

constexpr KeySpec segments(int min) {
  return {"segments", K::integer, jr::Range{double(min), double(primitive_defaults::kMaxSegments)}};
}
constexpr KeySpec rings(int min) {
  return {"rings", K::integer, jr::Range{double(min), double(primitive_defaults::kMaxSegments)}};
}

template <std::size_t N> constexpr std::array<KeySpec, kObjectKeyCount + N> with_parameters(std::array<KeySpec, N> p) {
  std::array<KeySpec, kObjectKeyCount + N> out;
  std::copy(kObjectKeys.begin(), kObjectKeys.end(), out.begin());
  std::copy(p.begin(), p.end(), out.begin() + kObjectKeyCount);
  return out;
}

// A mesh object's own parameters: the alpha mode of the mesh file's materials.
const KeySpec mesh_alpha_mode{"alpha_mode", K::text};
const KeySpec mesh_alpha_cutoff{"alpha_cutoff", K::number, jr::in_float(jr::left_open(0, 1))};
const auto mesh_keys = with_parameters<2>({{mesh_alpha_mode, mesh_alpha_cutoff}});
const auto plane_keys = with_parameters<1>({{{"size", K::number_or_numbers, length, 2}}});
const auto cube_keys = with_parameters<1>({{{"size", K::number_or_numbers, length, 3}}});
const auto sphere_keys = with_parameters<3>({{{"radius", K::number, length}, segments(3), rings(2)}});
const auto torus_keys =
    with_parameters<4>({{{"radius", K::number, length}, {"tube", K::number, length}, segments(3), rings(3)}});
const auto cylinder_keys =
    with_parameters<3>({{{"radius", K::number, length}, {"height", K::number, length}, segments(3)}});

const KeySpec all_parameters[] = {{"size", K::number_or_numbers, length, 3},
                                  {"radius", K::number, length},
                                  {"tube", K::number, length},
                                  {"height", K::number, length},
                                  segments(3),
                                  rings(2),
                                  mesh_alpha_mode,
                                  mesh_alpha_cutoff};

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
    {"mesh", {"objects[] mesh", mesh_keys}},    {"plane", {"objects[] plane", plane_keys}},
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
                               animation = animation_keys, camera_key = camera_key_keys, orbit = orbit_keys,
                               light_key = light_key_keys, transform_key = transform_key_keys,
                               any_primitive_parameter = all_parameters, import_entry = import_keys;

std::span<const KeySpec> light(std::string_view type) {
  return find(light_types, type, light_keys);
}

std::span<const KeySpec> object(std::string_view kind) {
  return find(object_kinds, kind, kObjectKeys);
}

std::vector<std::string_view> primitive_parameters(std::string_view kind) {
  std::vector<std::string_view> out;
  for (const KeySpec& k : object(kind).subspan(kObjectKeyCount))
    out.push_back(k.name);
  return out;
}

const KeySpec& find_key(std::span<const KeySpec> keys, std::string_view name) {
  for (const KeySpec& k : keys)
    if (k.name == name)
      return k;
  throw std::logic_error("no key " + std::string(name) + " in its key table");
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
    out.insert(out.end(), {{"animation", animation},
                           {"camera.keys[]", camera_key},
                           {"camera.orbit", orbit},
                           {"lights[].keys[]", light_key},
                           {"objects[].transform.keys[]", transform_key},
                           {"import[]", import_entry}});
    return out;
  }();
  return all;
}

} // namespace clr::scene_keys
