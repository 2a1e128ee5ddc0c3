// An animated scene at a time: every keyed quantity interpolated between the
// keys around it (linearly, rotations spherically), the orbit's eye on its
// circle, then the moved scene checked as the loader checks a still one.
#include "clraster/clraster.hpp"

#include "scene/scene_error.hpp"
#include "scene/scene_text.hpp"
#include "scene/scene_values.hpp"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

namespace clr {
namespace {

// The key at or before `time` and the share of the way to the next one
// (0 at a key, so a key's own value comes back exactly).
template <class T> std::pair<std::size_t, double> segment(const Track<T>& track, double time) {
  if (time <= track.front().time)
    return {0, 0.0};
  if (time >= track.back().time)
    return {track.size() - 1, 0.0};
  const auto next =
      std::upper_bound(track.begin(), track.end(), time, [](double t, const Key<T>& k) { return t < k.time; });
  const std::size_t i = std::size_t(next - track.begin()) - 1;
  return {i, (time - track[i].time) / (track[i + 1].time - track[i].time)};
}

template <class T> T linear(const Track<T>& track, double time) {
  const auto [i, u] = segment(track, time);
  if (u == 0.0)
    return track[i].value;
  return (1.0 - u) * track[i].value + u * track[i + 1].value; // exact at both ends
}

std::string time_text(double time) {
  return "at time " + format_number(time) + " s";
}

void fail_camera(const Scene& scene, double time, const std::string& reason) {
  throw SceneError(scene.path, "camera", time_text(time) + " (from its keys or orbit) " + reason);
}

void move_camera(Scene& scene, const CameraMotion& m, const Animation& a, double time) {
  Camera& c = scene.camera;
  if (m.orbit) {
    c.eye = orbit_eye(*m.orbit, a, time);
    c.target = m.orbit->center;
  }
  if (!m.eye.empty())
    c.eye = sample(m.eye, time);
  if (!m.target.empty())
    c.target = sample(m.target, time);
  if (!m.up.empty())
    c.up = sample(m.up, time);
  if (!m.fov_y.empty())
    c.fov_y_deg = sample(m.fov_y, time);
  if (!m.moves())
    return;
  const glm::dvec3 view = c.target - c.eye;
  if (!(glm::length(view) > 0) || !std::isfinite(glm::length(view)))
    fail_camera(scene, time, "puts the eye on the target");
  if (!(glm::length(c.up) > 0))
    fail_camera(scene, time, "has an up vector of zero length");
  if (glm::length(glm::cross(glm::normalize(c.up), glm::normalize(view))) < 1e-6)
    fail_camera(scene, time, "has its up vector parallel to the view direction");
}

void move_light(Light& l, const LightMotion& m, double time) {
  if (!m.position.empty())
    l.position = sample(m.position, time);
  if (!m.direction.empty())
    l.direction = glm::normalize(sample(m.direction, time)); // keys are never opposite (the loader checks)
  if (!m.color.empty())
    l.color = glm::vec3(sample(m.color, time));
  if (!m.intensity.empty())
    l.intensity = float(sample(m.intensity, time));
}

glm::dmat4 object_model(const ObjectMotion& m, double time) {
  const glm::dvec3 t = m.translate_keys.empty() ? m.translate : sample(m.translate_keys, time);
  const glm::dquat r = m.rotate_keys.empty() ? m.rotate : sample(m.rotate_keys, time);
  const glm::dvec3 s = m.scale_keys.empty() ? m.scale : sample(m.scale_keys, time);
  return glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
}

} // namespace

glm::dvec3 sample(const Track<glm::dvec3>& track, double time) {
  return linear(track, time);
}

double sample(const Track<double>& track, double time) {
  return linear(track, time);
}

glm::dquat sample(const Track<glm::dquat>& track, double time) {
  const auto [i, u] = segment(track, time);
  if (u == 0.0)
    return track[i].value;
  return glm::normalize(glm::slerp(track[i].value, track[i + 1].value, u));
}

glm::dvec3 orbit_eye(const Orbit& orbit, const Animation& animation, double time) {
  const double start = animation.first_frame / animation.fps;
  const double angle = 2 * std::numbers::pi * orbit.turns * (time - start) / animation.duration();
  return orbit.center + glm::dvec3(orbit.radius * std::sin(angle), orbit.height, orbit.radius * std::cos(angle));
}

Scene scene_at_time(const Scene& scene, double time) {
  Scene out = scene;
  if (!scene.animation)
    return out;
  const Animation& a = *scene.animation;
  move_camera(out, a.camera, a, time);
  for (std::size_t i = 0; i < a.lights.size() && i < out.lights.size(); ++i)
    move_light(out.lights[i], a.lights[i], time);
  for (std::size_t i = 0; i < a.objects.size() && i < out.objects.size(); ++i)
    if (a.objects[i].moves()) {
      out.objects[i].model = object_model(a.objects[i], time);
      check_transform_scale(out.objects[i].model, scene.path, "objects[" + std::to_string(i) + "].transform");
    }
  try {
    check_scene_values(out);
  } catch (const SceneError& e) {
    throw SceneError(e.file(), e.where(), e.reason() + " (" + time_text(time) + ")");
  }
  return out;
}

Scene scene_at_frame(const Scene& scene, int frame) {
  if (!scene.animation) {
    if (frame < 0)
      throw SceneError(scene.path, "", "frame " + std::to_string(frame) + " is negative");
    return scene;
  }
  const Animation& a = *scene.animation;
  if (frame < a.first_frame || frame > a.last_frame)
    throw SceneError(scene.path, "animation.frames",
                     "frame " + std::to_string(frame) + " is outside the scene's frame range " +
                         std::to_string(a.first_frame) + ".." + std::to_string(a.last_frame));
  return scene_at_time(scene, frame / a.fps);
}

} // namespace clr
