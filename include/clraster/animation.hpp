// Motion in a scene (docs/scene-format-extensions.md, "Animation"): keyframes
// with a time in seconds for the camera, the lights and object transforms,
// interpolated linearly (spherically for rotations), and the frame range and
// rate the scene declares. Frame f is at time f / fps. Public: plain structs
// over the standard library and GLM.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <optional>
#include <vector>

namespace clr {

template <class T> struct Key {
  double time = 0; // seconds
  T value{};
};
// Keys in strictly increasing time; empty: the quantity does not move. Before
// the first key the first value holds, after the last the last.
template <class T> using Track = std::vector<Key<T>>;

// The camera on a circle around `center`: at the first frame the eye is at
// center + (0, height, radius), turning counter-clockwise seen from +y, `turns`
// times over the frame range (the frame after the last closes the circle).
struct Orbit {
  glm::dvec3 center{0.0};
  double radius = 1, height = 0, turns = 1;
};

struct CameraMotion {
  std::optional<Orbit> orbit; // sets eye and target
  Track<glm::dvec3> eye, target, up;
  Track<double> fov_y;
  bool moves() const { return orbit || !eye.empty() || !target.empty() || !up.empty() || !fov_y.empty(); }
};

struct LightMotion {
  Track<glm::dvec3> position, direction, color;
  Track<double> intensity;
  bool moves() const { return !position.empty() || !direction.empty() || !color.empty() || !intensity.empty(); }
};

// An object's transform as translate, rotate and scale (T * R * S), each
// either still (the transform's own value) or keyed.
struct ObjectMotion {
  glm::dvec3 translate{0.0};
  glm::dquat rotate{1, 0, 0, 0};
  glm::dvec3 scale{1.0};
  Track<glm::dvec3> translate_keys, scale_keys;
  Track<glm::dquat> rotate_keys;
  bool moves() const { return !translate_keys.empty() || !rotate_keys.empty() || !scale_keys.empty(); }
};

struct Animation {
  double fps = 24;
  int first_frame = 0, last_frame = 0; // inclusive
  CameraMotion camera;
  std::vector<LightMotion> lights;   // one per Scene::lights
  std::vector<ObjectMotion> objects; // one per Scene::objects
  double duration() const { return double(last_frame - first_frame + 1) / fps; }
};

// Interpolation of one track at `time` (the track must not be empty).
glm::dvec3 sample(const Track<glm::dvec3>& track, double time);
double sample(const Track<double>& track, double time);
glm::dquat sample(const Track<glm::dquat>& track, double time); // slerp
// The orbit's eye at `time`.
glm::dvec3 orbit_eye(const Orbit& orbit, const Animation& animation, double time);

} // namespace clr
