// The animation of a scene file: the frame range and rate, the keys of the
// camera, lights and object transforms, and the camera's orbit. Every key is
// read through its table (scene_keys.hpp), so its values have the ranges of
// the keys they animate; keys must come in increasing time, and what would
// make an interpolated value invalid (opposite directions, a rotation the
// short way would not follow, a scale through zero) is refused here.
#include "scene/scene_animation.hpp"

#include "clraster/clraster.hpp" // scene_at_time
#include "scene/scene_keys.hpp"
#include "scene/scene_sections.hpp"
#include "scene/scene_text.hpp"

#include <algorithm>
#include <cmath>

namespace clr::scene_sections {
namespace {

namespace keys = scene_keys;

void parse_timing(const jr::Node& node, Animation& a) {
  const jr::Object o(node, keys::animation);
  a.fps = o.require("fps").number();
  const jr::Node frames = o.require("frames");
  const std::vector<double> f = frames.numbers();
  if (f[0] != std::floor(f[0]) || f[1] != std::floor(f[1]))
    frames.fail("frame numbers must be whole numbers");
  if (f[1] < f[0])
    frames.fail("the last frame (" + format_number(f[1]) + ") is before the first (" + format_number(f[0]) + ")");
  a.first_frame = int(f[0]);
  a.last_frame = int(f[1]);
}

// A `keys` array or an orbit needs the frame rate to mean anything.
void require_timing(const jr::Node& node, bool timed) {
  if (!timed)
    node.fail("needs the scene's animation section (\"animation\": {\"fps\": ..., \"frames\": [first, last]})");
}

// The keys of one `keys` array, each with its time and at least one value,
// in strictly increasing time.
std::vector<jr::Object> read_keys(const jr::Node& array, std::span<const jr::KeySpec> table, bool timed) {
  require_timing(array, timed);
  std::vector<jr::Object> out;
  for (const jr::Node& k : array.elements()) {
    if (!k.json().is_object())
      k.fail("expected a key object {\"time\": seconds, ...}, got " + jr::describe(k.json()));
    const jr::Object o(k, table);
    const jr::Node time = o.require("time");
    if (!out.empty() && !(time.number() > out.back().require("time").number()))
      time.fail(format_number(time.number()) + " is not after the previous key's time " +
                format_number(out.back().require("time").number()) + " (keys must be in increasing time)");
    if (std::none_of(table.begin() + 1, table.end(), [&](const jr::KeySpec& s) { return o.has(s.name); }))
      k.fail("sets nothing but its time");
    out.push_back(o);
  }
  if (out.empty())
    array.fail("has no keys (give at least one, or leave keys out)");
  return out;
}

template <class T, class F> Track<T> track(const std::vector<jr::Object>& keys, std::string_view name, F value_of) {
  Track<T> t;
  for (const jr::Object& k : keys)
    if (const auto n = k.get(name))
      t.push_back({k.require("time").number(), value_of(*n)});
  return t;
}

glm::dvec3 vector_of(const jr::Node& n) {
  return n.vec3();
}

double number_of(const jr::Node& n) {
  return n.number();
}

// Unit directions, no two neighbours opposite (their blend would pass through zero).
Track<glm::dvec3> direction_track(const std::vector<jr::Object>& keys, std::string_view name) {
  Track<glm::dvec3> t;
  for (const jr::Object& k : keys)
    if (const auto n = k.get(name)) {
      const glm::dvec3 d = unit_vector(*n, n->vec3());
      if (!t.empty() && glm::length(glm::cross(d, t.back().value)) < 1e-9 && glm::dot(d, t.back().value) < 0)
        n->fail("is opposite to the previous key's (the blend between them would have zero length): add a key in "
                "between");
      t.push_back({k.require("time").number(), d});
    }
  return t;
}

Orbit parse_orbit(const jr::Node& node, bool timed) {
  require_timing(node, timed);
  const jr::Object o(node, keys::orbit);
  Orbit orbit;
  if (const auto c = o.get("center"))
    orbit.center = c->vec3();
  orbit.radius = o.require("radius").number();
  if (const auto h = o.get("height"))
    orbit.height = h->number();
  if (const auto t = o.get("turns"))
    orbit.turns = t->number();
  return orbit;
}

CameraMotion parse_camera_motion(const jr::Node& node, bool timed) {
  const jr::Object camera(node, keys::camera);
  CameraMotion m;
  if (const auto orbit = camera.get("orbit"))
    m.orbit = parse_orbit(*orbit, timed);
  const auto array = camera.get("keys");
  if (!array)
    return m;
  const std::vector<jr::Object> k = read_keys(*array, keys::camera_key, timed);
  if (m.orbit)
    for (const jr::Object& key : k) {
      jr::reject_key(key.node(), "eye", "is set by camera.orbit");
      jr::reject_key(key.node(), "target", "is set by camera.orbit");
    }
  m.eye = track<glm::dvec3>(k, "eye", vector_of);
  m.target = track<glm::dvec3>(k, "target", vector_of);
  m.up = track<glm::dvec3>(k, "up", [](const jr::Node& n) {
    unit_vector(n, n.vec3()); // not zero
    return n.vec3();
  });
  m.fov_y = track<double>(k, "fov_y", number_of);
  return m;
}

std::optional<jr::Node> child(const jr::Node& node, const char* key) {
  const auto it = node.json().find(key);
  if (it == node.json().end())
    return std::nullopt;
  return jr::Node(*it, jr::child_path(node.path(), key), node.file());
}

LightMotion parse_light_motion(const jr::Node& node, const Light& light, bool timed) {
  LightMotion m;
  const auto array = child(node, "keys");
  if (!array)
    return m;
  const std::vector<jr::Object> k = read_keys(*array, keys::light_key, timed);
  const bool positioned = light.type == LightType::point || light.type == LightType::spot;
  const bool aimed = light.type == LightType::directional || light.type == LightType::spot;
  const std::string type = light.type == LightType::ambient       ? "an ambient"
                           : light.type == LightType::point       ? "a point"
                           : light.type == LightType::directional ? "a directional"
                                                                  : "a spot";
  for (const jr::Object& key : k) {
    if (!positioned)
      jr::reject_key(key.node(), "position", "does not apply to " + type + " light");
    if (!aimed)
      jr::reject_key(key.node(), "direction", "does not apply to " + type + " light");
  }
  m.position = track<glm::dvec3>(k, "position", vector_of);
  m.direction = direction_track(k, "direction");
  m.color = track<glm::dvec3>(k, "color", [](const jr::Node& n) { return n.colour(); });
  m.intensity = track<double>(k, "intensity", number_of);
  return m;
}

glm::dquat rotation_of(const jr::Node& n) {
  const std::vector<double> v = n.numbers();
  return glm::angleAxis(glm::radians(v[3]), unit_vector(n, {v[0], v[1], v[2]}));
}

// Between neighbouring keys a rotation takes the short way (slerp), so keys
// 180 degrees or more apart, as written, would not turn the way they read.
Track<glm::dquat> rotation_track(const std::vector<jr::Object>& keys) {
  Track<glm::dquat> t;
  for (const jr::Object& k : keys)
    if (const auto n = k.get("rotate")) {
      const glm::dquat q = rotation_of(*n);
      if (!t.empty() && !(glm::dot(q, t.back().value) > 1e-9))
        n->fail("turns 180 degrees or more from the previous key (between keys a rotation takes the short way): add "
                "a key in between");
      t.push_back({k.require("time").number(), q});
    }
  return t;
}

// Every scale component keeps its sign: the object never passes through zero
// size, and never turns mirrored (its winding is fixed when it is prepared).
Track<glm::dvec3> scale_track(const std::vector<jr::Object>& keys) {
  Track<glm::dvec3> t;
  for (const jr::Object& k : keys)
    if (const auto n = k.get("scale")) {
      const glm::dvec3 s = parse_scale(*n);
      if (!t.empty() && glm::any(glm::notEqual(glm::sign(s), glm::sign(t.back().value))))
        n->fail("changes the sign of a component from the previous key (the object would pass through zero size)");
      t.push_back({k.require("time").number(), s});
    }
  return t;
}

ObjectMotion parse_object_motion(const jr::Node& object, bool timed) {
  ObjectMotion m;
  const auto transform = child(object, "transform");
  const auto array = transform ? child(*transform, "keys") : std::nullopt;
  if (!array)
    return m;
  const jr::Object o(*transform, keys::transform);
  if (o.has("matrix"))
    array->fail("an object given by a matrix cannot be animated: give translate, rotate and scale instead");
  const std::vector<jr::Object> k = read_keys(*array, keys::transform_key, timed);
  if (const auto t = o.get("translate"))
    m.translate = t->vec3();
  if (const auto r = o.get("rotate"))
    m.rotate = rotation_of(*r);
  if (const auto s = o.get("scale"))
    m.scale = parse_scale(*s);
  m.translate_keys = track<glm::dvec3>(k, "translate", vector_of);
  m.rotate_keys = rotation_track(k);
  m.scale_keys = scale_track(k);
  return m;
}

} // namespace

void parse_animation(const jr::Object& root, Scene& scene) {
  Animation a;
  const auto timing = root.get("animation");
  if (timing)
    parse_timing(*timing, a);
  if (const auto camera = root.get("camera")) // absent when an import brings the file's camera: it stays still
    a.camera = parse_camera_motion(*camera, bool(timing));
  if (const auto lights = root.get("lights")) {
    const std::vector<jr::Node> nodes = lights->elements();
    for (std::size_t i = 0; i < nodes.size() && i < scene.lights.size(); ++i)
      a.lights.push_back(parse_light_motion(nodes[i], scene.lights[i], bool(timing)));
  }
  if (const auto objects = root.get("objects"))
    for (const jr::Node& node : objects->elements())
      a.objects.push_back(parse_object_motion(node, bool(timing)));
  if (!timing)
    return; // nothing moves: every keys array and orbit needs the section
  a.lights.resize(scene.lights.size());
  a.objects.resize(scene.objects.size());
  scene.animation = std::move(a);
  scene = scene_at_time(scene, 0.0);
}

} // namespace clr::scene_sections
