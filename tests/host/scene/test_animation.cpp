// Animation (docs/scene-format-extensions.md, "Animation"): interpolation of
// every animated quantity at and between keys against hand-computed values,
// the orbit, frames and their range, and the loader's checks of keys.
#include "clraster/clraster.hpp"
#include "scene_test_util.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace clr {
namespace {

using nlohmann::json;
using test::error_of;

json animated_scene() {
  return json::parse(R"({
    "format": "clraster-scene/1",
    "image": { "width": 32, "height": 24 },
    "animation": { "fps": 10, "frames": [0, 20] },
    "camera": { "eye": [0, 0, 5], "target": [0, 0, 0], "fov_y": 40,
                "keys": [ { "time": 0, "eye": [0, 0, 5], "fov_y": 40 }, { "time": 1, "eye": [2, 4, 9], "fov_y": 60 } ] },
    "lights": [
      { "type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "cutoff": 40,
        "keys": [ { "time": 0.5, "position": [1, 5, 0], "direction": [-1, -1, 0], "color": [1, 0, 0], "intensity": 1 },
                  { "time": 1.5, "position": [3, 5, 0], "direction": [1, -1, 0], "color": [0, 0, 1], "intensity": 3 } ] }
    ],
    "objects": [
      { "primitive": "cube", "transform": { "translate": [1, 2, 3], "scale": 2,
        "keys": [ { "time": 0, "rotate": [0, 1, 0, 0], "scale": 2 }, { "time": 2, "rotate": [0, 1, 0, 90], "scale": [2, 4, 2] } ] } },
      { "primitive": "sphere", "transform": { "translate": [0, -1, 0] } }
    ]
  })");
}

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Animation, TracksAreExactAtKeysLinearBetweenAndHeldOutside) {
  const Track<glm::dvec3> t = {{1, {0, 0, 0}}, {3, {2, 4, -6}}, {4, {2, 4, 0}}};
  EXPECT_EQ(sample(t, 0.0), glm::dvec3(0, 0, 0)); // before the first key
  EXPECT_EQ(sample(t, 1.0), glm::dvec3(0, 0, 0));
  EXPECT_EQ(sample(t, 3.0), glm::dvec3(2, 4, -6)); // exact at a key
  EXPECT_EQ(sample(t, 4.0), glm::dvec3(2, 4, 0));
  EXPECT_EQ(sample(t, 9.0), glm::dvec3(2, 4, 0)); // after the last
  expect_near(sample(t, 1.5), {0.5, 1, -1.5});    // a quarter of the way from 1 to 3
  expect_near(sample(t, 3.5), {2, 4, -3});
  const Track<double> s = {{0, 40}, {1, 60}};
  EXPECT_DOUBLE_EQ(sample(s, 0.25), 45);
}

TEST(Animation, RotationsSlerp) {
  const glm::dvec3 y(0, 1, 0);
  const Track<glm::dquat> t = {{0, glm::angleAxis(0.0, y)}, {2, glm::angleAxis(glm::radians(90.0), y)}};
  // A quarter of the way: 22.5 degrees about y (slerp is uniform in angle, a lerp would not be).
  const glm::dquat q = sample(t, 0.5);
  const glm::dquat want = glm::angleAxis(glm::radians(22.5), y);
  EXPECT_NEAR(glm::dot(q, want), 1.0, 1e-12);
  const glm::dvec3 x = q * glm::dvec3(1, 0, 0);
  expect_near(x, {std::cos(glm::radians(22.5)), 0, -std::sin(glm::radians(22.5))});
}

TEST(Animation, OrbitStartsOnPlusZAndTurnsOverTheRange) {
  Animation a;
  a.fps = 10;
  a.first_frame = 0;
  a.last_frame = 39; // 40 frames = 4 s per turn
  const Orbit o{{1, 2, 3}, 5, 2, 1};
  expect_near(orbit_eye(o, a, 0), {1, 4, 8});
  expect_near(orbit_eye(o, a, 1), {6, 4, 3}); // a quarter turn, counter-clockwise from +y: +z to +x
  expect_near(orbit_eye(o, a, 4), {1, 4, 8}, 1e-9);
}

TEST(Animation, SceneAtFrameMovesCameraLightsAndObjects) {
  const Scene s = test::load_json(animated_scene());
  ASSERT_TRUE(s.animation);
  // The loaded scene is the scene at time 0.
  EXPECT_EQ(s.camera.eye, glm::dvec3(0, 0, 5));
  EXPECT_EQ(s.lights[0].position, glm::dvec3(1, 5, 0)); // held before its first key (0.5 s)
  EXPECT_EQ(s.objects[1].model, glm::translate(glm::dmat4(1), glm::dvec3(0, -1, 0))); // still: as written
  const Scene f5 = scene_at_frame(s, 5);                                              // 0.5 s
  expect_near(f5.camera.eye, {1, 2, 7});
  EXPECT_NEAR(f5.camera.fov_y_deg, 50, 1e-12);
  expect_near(f5.lights[0].position, {1, 5, 0});
  const Scene f10 = scene_at_frame(s, 10); // 1 s: halfway between the light's keys
  expect_near(f10.lights[0].position, {2, 5, 0});
  expect_near(glm::dvec3(f10.lights[0].color), {0.5, 0, 0.5}, 1e-7);
  EXPECT_NEAR(f10.lights[0].intensity, 2.0, 1e-6);
  expect_near(f10.lights[0].direction, {0, -1, 0}); // the blend of unit (-1, -1, 0) and (1, -1, 0), unit length
  // Object 0 at 1 s: translate (1, 2, 3), rotate 45 degrees about y, scale (2, 3, 2).
  const glm::dvec3 p = glm::dvec3(f10.objects[0].model * glm::dvec4(1, 1, 0, 1));
  const double c = std::cos(glm::radians(45.0));
  expect_near(p, {1 + 2 * c, 2 + 3, 3 - 2 * c});
  EXPECT_EQ(f10.objects[1].model, s.objects[1].model);
}

TEST(Animation, FramesOutsideTheRangeAndStillScenes) {
  const Scene s = test::load_json(animated_scene());
  EXPECT_EQ(error_of([&] { scene_at_frame(s, 21); }),
            "test.json: animation.frames: frame 21 is outside the scene's frame range 0..20");
  const Scene still = test::load_json(test::minimal_scene());
  EXPECT_FALSE(still.animation);
  EXPECT_EQ(scene_at_frame(still, 7).camera.eye, still.camera.eye);
}

std::string error_with(const std::string& pointer, const json& value) {
  json doc = animated_scene();
  doc[json::json_pointer(pointer)] = value;
  return error_of([&] { test::load_json(doc); });
}

TEST(Animation, LoaderChecksKeys) {
  EXPECT_EQ(error_with("/camera/keys/1/time", 0),
            "test.json: camera.keys[1].time: 0 is not after the previous key's time 0 (keys must be in increasing "
            "time)");
  EXPECT_NE(error_with("/camera/keys/1/eyes", json::array({1, 2, 3})).find("camera.keys[1]"), std::string::npos);
  EXPECT_EQ(error_with("/camera/keys/1/fov_y", 200), "test.json: camera.keys[1].fov_y: 200 is out of range (0, 180)");
  EXPECT_EQ(error_with("/camera/keys/0", json::parse(R"({"time": 0})")),
            "test.json: camera.keys[0]: sets nothing but its time");
  EXPECT_EQ(error_with("/lights/0/keys/1/direction", json::array({1, 1, 0})),
            "test.json: lights[0].keys[1].direction: is opposite to the previous key's (the blend between them "
            "would have zero length): add a key in between");
  EXPECT_EQ(error_with("/objects/0/transform/keys/1/rotate", json::array({0, 1, 0, 180})),
            "test.json: objects[0].transform.keys[1].rotate: turns 180 degrees or more from the previous key (between "
            "keys a rotation takes the short way): add a key in between");
  EXPECT_EQ(error_with("/objects/0/transform/keys/1/scale", json::array({-2, 4, 2})),
            "test.json: objects[0].transform.keys[1].scale: changes the sign of a component from the previous key "
            "(the object would pass through zero size)");
  EXPECT_EQ(error_with("/animation/frames", json::array({5, 2})),
            "test.json: animation.frames: the last frame (2) is before the first (5)");
}

TEST(Animation, MatrixObjectsCannotBeAnimated) {
  json doc = animated_scene();
  doc["objects"][0]["transform"] =
      json::parse(R"({"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "keys": [{"time": 0, "translate": [0, 0, 0]}]})");
  EXPECT_EQ(error_of([&] { test::load_json(doc); }),
            "test.json: objects[0].transform.keys: an object given by a matrix cannot be animated: give translate, "
            "rotate and scale instead");
}

TEST(Animation, KeysNeedTheAnimationSectionAndOrbitReplacesEye) {
  json doc = animated_scene();
  doc.erase("animation");
  EXPECT_EQ(error_of([&] { test::load_json(doc); }),
            "test.json: camera.keys: needs the scene's animation section (\"animation\": {\"fps\": ..., \"frames\": "
            "[first, last]})");
  doc = animated_scene();
  doc["camera"] = json::parse(R"({"orbit": {"radius": 4, "height": 1}})");
  const Scene s = test::load_json(doc);
  expect_near(s.camera.eye, {0, 1, 4});
  doc["camera"]["eye"] = json::array({0, 0, 5});
  EXPECT_EQ(error_of([&] { test::load_json(doc); }), "test.json: camera.eye: is set by camera.orbit (leave it out)");
  doc = animated_scene();
  doc["camera"]["orbit"] = json::parse(R"({"radius": 4})");
  doc["camera"].erase("eye");
  doc["camera"].erase("target");
  EXPECT_EQ(error_of([&] { test::load_json(doc); }), "test.json: camera.keys[0].eye: is set by camera.orbit");
  EXPECT_EQ(error_with("/camera/keys/1/eye", json::array({0, 0, 0})),
            "<no error>"); // eye (0, 0, 0) = target only at time 1: the frame at 1 s fails
  doc = animated_scene();
  doc["camera"]["keys"][1]["eye"] = json::array({0, 0, 0});
  const Scene bad = test::load_json(doc);
  EXPECT_EQ(error_of([&] { scene_at_frame(bad, 10); }),
            "test.json: camera: at time 1 s (from its keys or orbit) puts the eye on the target");
}

} // namespace
} // namespace clr
