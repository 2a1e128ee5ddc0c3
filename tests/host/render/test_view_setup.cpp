// box_outside_view (render/view_setup.cpp): a view skips an object whose box
// lies outside one plane of its frustum (shadow-map faces, view_layout.cpp).
// Exact only if setup would have found every triangle of the object outside,
// so each culled box is checked against setup's own per-vertex test
// (kernels/setup.cl, outside_view16, on vertex.cl's float transform) at its
// corners and at points inside it.
#include "render/view_layout.hpp"
#include "render/view_setup.hpp"
#include "scene/primitives.hpp"
#include "support/scene_builder.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <limits>
#include <random>

namespace clr::test {
namespace {

clr_ViewParams test_view(bool orthographic) {
  clr_ViewParams v{};
  v.orthographic = orthographic ? 1u : 0u;
  v.proj_x = orthographic ? 0.06f : 1.2f;
  v.proj_y = orthographic ? 0.1f : 1.8f;
  v.near = 0.5f;
  v.far = 40.0f;
  v.width = 256;
  v.height = 160;
  return v;
}

// The planes of setup's test (bit k: plane k) that the vertex lies outside,
// transformed as vertex.cl does (float, the matrix rounded to float).
unsigned outside_planes(const glm::dvec3& p, const glm::dmat4& mv, const clr_ViewParams& v) {
  float m[12];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      m[4 * r + c] = float(mv[c][r]);
  const float x = float(p.x), y = float(p.y), z = float(p.z);
  const float vx = std::fma(m[0], x, std::fma(m[1], y, std::fma(m[2], z, m[3])));
  const float vy = std::fma(m[4], x, std::fma(m[5], y, std::fma(m[6], z, m[7])));
  const float vz = std::fma(m[8], x, std::fma(m[9], y, std::fma(m[10], z, m[11])));
  const float d = -vz, w = v.orthographic ? 1.0f : d;
  const float X = (vx * v.proj_x + w) * (0.5f * float(v.width)), Y = (w - vy * v.proj_y) * (0.5f * float(v.height));
  return unsigned(X < 0.0f) | unsigned(X > float(v.width) * w) << 1 | unsigned(Y < 0.0f) << 2 |
         unsigned(Y > float(v.height) * w) << 3 | unsigned(d < v.near) << 4 | unsigned(d > v.far) << 5;
}

TEST(ViewSetup, EveryCulledBoxIsOutsideOneOfSetupsPlanesAtEachOfItsPoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0), centre(-30.0, 30.0), axis(-1.0, 1.0);
  for (bool orthographic : {false, true}) {
    const clr_ViewParams view = test_view(orthographic);
    int culled = 0, kept = 0;
    for (int i = 0; i < 4000; ++i) {
      glm::dvec3 a(axis(rng), axis(rng), axis(rng));
      if (glm::length(a) < 1e-3)
        continue;
      const glm::dmat4 mv = glm::rotate(glm::translate(glm::dmat4(1.0), {centre(rng), centre(rng), centre(rng) - 20.0}),
                                        6.283 * unit(rng), glm::normalize(a));
      const glm::dvec3 c(centre(rng), centre(rng), centre(rng)), half(3 * unit(rng), 3 * unit(rng), 3 * unit(rng));
      const glm::vec3 lo(c - half), hi(c + half);
      if (!box_outside_view(lo, hi, mv, view)) {
        ++kept;
        continue;
      }
      ++culled;
      unsigned common = 63;
      for (int k = 0; k < 8 + 64; ++k) {
        glm::dvec3 t =
            k < 8 ? glm::dvec3(k & 1, (k >> 1) & 1, (k >> 2) & 1) : glm::dvec3(unit(rng), unit(rng), unit(rng));
        common &= outside_planes(glm::dvec3(lo) + t * glm::dvec3(hi - lo), mv, view);
      }
      ASSERT_NE(common, 0u) << "box " << i << (orthographic ? " (orthographic)" : " (perspective)")
                            << " culled, yet its points are not all outside one plane";
    }
    // Both outcomes occur, so the check above is not vacuous.
    EXPECT_GT(culled, 500) << orthographic;
    EXPECT_GT(kept, 100) << orthographic;
  }
}

TEST(ViewSetup, BoxesInsideOrAcrossTheFrustumAreKept) {
  const clr_ViewParams view = test_view(false);
  const glm::dmat4 mv(1.0); // object space = view space: the frustum looks down -z
  EXPECT_FALSE(box_outside_view({-1, -1, -6}, {1, 1, -4}, mv, view)) << "inside";
  EXPECT_FALSE(box_outside_view({-1, -1, -1}, {1, 1, 1}, mv, view)) << "across the near plane";
  EXPECT_FALSE(box_outside_view({-1, -1, -50}, {1, 1, -30}, mv, view)) << "across the far plane";
  EXPECT_TRUE(box_outside_view({-1, -1, -0.4f}, {1, 1, 3}, mv, view)) << "before the near plane";
  EXPECT_TRUE(box_outside_view({-1, -1, -60}, {1, 1, -45}, mv, view)) << "beyond the far plane";
  EXPECT_TRUE(box_outside_view({20, -1, -6}, {25, 1, -4}, mv, view)) << "right of the frustum";
  EXPECT_TRUE(box_outside_view({-1, -25, -6}, {1, -20, -4}, mv, view)) << "below the frustum";
}

TEST(ViewSetup, EmptyBoxesAreCulledAndUnboundedOrNanBoxesKept) {
  const clr_ViewParams view = test_view(false);
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(box_outside_view(glm::vec3(inf), glm::vec3(-inf), glm::dmat4(1.0), view)) << "no vertices";
  EXPECT_FALSE(box_outside_view(glm::vec3(-inf), glm::vec3(inf), glm::dmat4(1.0), view)) << "NaN vertices";
  EXPECT_FALSE(box_outside_view({nan, 0, -6}, {1, 1, -4}, glm::dmat4(1.0), view));
  EXPECT_FALSE(box_outside_view({20, -1, -6}, {inf, 1, -4}, glm::dmat4(1.0), view)) << "an infinite corner";
}

// Two faces of a light at the origin, one looking along +x and one along -x,
// and a sphere on either side: each face keeps the sphere it sees and skips
// the other (and a non-caster everywhere).
TEST(ViewSetup, ShadowFacesSkipTheCastersTheirFrustumMisses) {
  Scene scene = empty_scene(8, 8);
  add_object(scene, make_sphere(0.5, 12, 6), 0, glm::translate(glm::dmat4(1.0), {5.0, 0.0, 0.0}));
  add_object(scene, make_sphere(0.5, 12, 6), 0, glm::translate(glm::dmat4(1.0), {-5.0, 0.0, 0.0}));
  add_object(scene, make_sphere(0.5, 12, 6), 0, glm::translate(glm::dmat4(1.0), {5.0, 0.5, 0.0})).casts_shadows = false;
  const SceneGeometry geometry = build_scene_geometry(scene);
  ASSERT_EQ(geometry.objects[0].box_lo, glm::vec3(-0.5f));
  ASSERT_EQ(geometry.objects[0].box_hi, glm::vec3(0.5f));
  FeaturePlan plan;
  ShadowSlot slot;
  slot.method = ShadowMethod::map;
  for (double x : {1.0, -1.0}) {
    ShadowFace face;
    face.light_view = glm::lookAt(glm::dvec3(0.0), glm::dvec3(x, 0, 0), glm::dvec3(0, 1, 0));
    face.params = test_view(false);
    face.params.proj_x = face.params.proj_y = 1.0f; // 90 degrees
    slot.faces.push_back(face);
  }
  plan.shadows.slots.push_back(slot);
  const ViewLayout layout(plan);
  const std::vector<clr_ObjectXform> records = layout.object_records(scene, geometry, plan.shadows, glm::dmat4(1.0));
  auto skip = [&](std::size_t face, std::size_t object) {
    return records[layout.shadow_face(face) * scene.objects.size() + object].skip;
  };
  EXPECT_EQ(skip(0, 0), 0u) << "+x face, sphere at +x";
  EXPECT_EQ(skip(0, 1), 1u) << "+x face, sphere at -x";
  EXPECT_EQ(skip(1, 0), 1u) << "-x face, sphere at +x";
  EXPECT_EQ(skip(1, 1), 0u) << "-x face, sphere at -x";
  EXPECT_EQ(skip(0, 2), 1u) << "not a caster";
}

// The camera's view skips what its frustum misses when given its parameters.
TEST(ViewSetup, CameraSkipsTheObjectsItsFrustumMisses) {
  Scene scene = empty_scene(8, 8);
  add_object(scene, make_sphere(0.5, 12, 6), 0, glm::translate(glm::dmat4(1.0), {0.0, 0.0, -5.0})); // in front
  add_object(scene, make_sphere(0.5, 12, 6), 0, glm::translate(glm::dmat4(1.0), {0.0, 0.0, 5.0}));  // behind
  const SceneGeometry geometry = build_scene_geometry(scene);
  const ViewLayout layout{FeaturePlan{}};
  const clr_ViewParams camera = test_view(false);
  const std::vector<clr_ObjectXform> culled =
      layout.object_records(scene, geometry, ShadowPlan{}, glm::dmat4(1.0), &camera);
  EXPECT_EQ(culled[layout.camera() + 0].skip, 0u);
  EXPECT_EQ(culled[layout.camera() + 1].skip, 1u);
  const std::vector<clr_ObjectXform> all = layout.object_records(scene, geometry, ShadowPlan{}, glm::dmat4(1.0));
  EXPECT_EQ(all[layout.camera() + 1].skip, 0u) << "without the camera's parameters nothing is culled";
}

// A floor (object 0) under a sphere resting on it (object 1): from a light
// above, no point of the scene lies beyond the floor's plane, so the floor
// shadows nothing and shadow views leave it out; from below, or with the
// sphere through the floor, it is kept.
TEST(ViewSetup, AFloorWithTheSceneOnItsLightsSideShadowsNothing) {
  Scene scene = empty_scene(8, 8);
  add_object(scene, make_plane(10.0, 10.0), 0);
  add_object(scene, make_sphere(0.5, 12, 6), 0, glm::translate(glm::dmat4(1.0), {1.0, 0.5, 0.0}));
  const SceneGeometry geometry = build_scene_geometry(scene);
  ASSERT_TRUE(geometry.objects[0].planar);
  ASSERT_FALSE(geometry.objects[1].planar);
  auto emitter = [](LightType type, glm::dvec3 v) {
    Emitter e;
    e.type = type;
    (type == LightType::directional ? e.direction : e.position) = v;
    return e;
  };
  PlaneShadowTest planes;
  EXPECT_TRUE(planes.shadows_nothing(scene, geometry, 0, emitter(LightType::point, {0, 5, 0}))) << "light above";
  EXPECT_FALSE(planes.shadows_nothing(scene, geometry, 0, emitter(LightType::point, {0, -5, 0}))) << "light below";
  EXPECT_FALSE(planes.shadows_nothing(scene, geometry, 0, emitter(LightType::point, {3, 0, 0}))) << "light on it";
  EXPECT_TRUE(planes.shadows_nothing(scene, geometry, 0, emitter(LightType::directional, {0.6, -0.8, 0})));
  EXPECT_FALSE(planes.shadows_nothing(scene, geometry, 0, emitter(LightType::directional, {0.6, 0.8, 0})));
  EXPECT_FALSE(planes.shadows_nothing(scene, geometry, 0, emitter(LightType::directional, {1, 0, 0}))) << "parallel";
  EXPECT_FALSE(planes.shadows_nothing(scene, geometry, 1, emitter(LightType::point, {0, 5, 0}))) << "not planar";
  // Moved: the kept extents follow the transform.
  const Emitter above = emitter(LightType::point, {0, 5, 0});
  scene.objects[1].model = glm::translate(glm::dmat4(1.0), {1.0, 0.3, 0.0});
  EXPECT_FALSE(planes.shadows_nothing(scene, geometry, 0, above)) << "sphere through the floor";
  scene.objects[1].model = glm::translate(glm::dmat4(1.0), {1.0, 0.5 - 1e-5, 0.0});
  EXPECT_TRUE(planes.shadows_nothing(scene, geometry, 0, above)) << "sunk by 1e-6 of the scene's size: resting";
  scene.objects[1].model = glm::translate(glm::dmat4(1.0), {1.0, 0.5, 0.0});
  // A tilted floor (and the sphere above it along its normal).
  const glm::dmat4 tilt = glm::rotate(glm::dmat4(1.0), 0.5, glm::dvec3(0, 0, 1));
  scene.objects[0].model = tilt;
  scene.objects[1].model = tilt * glm::translate(glm::dmat4(1.0), {1.0, 0.6, 0.0});
  EXPECT_TRUE(
      planes.shadows_nothing(scene, geometry, 0, emitter(LightType::point, glm::dvec3(tilt * glm::dvec4(0, 4, 1, 1)))));
  EXPECT_FALSE(planes.shadows_nothing(scene, geometry, 0,
                                      emitter(LightType::point, glm::dvec3(tilt * glm::dvec4(0, -4, 1, 1)))));
}

TEST(ViewSetup, ANonPlanarOrNanMeshIsNeverLeftOut) {
  Scene scene = empty_scene(8, 8);
  Mesh bent = make_plane(10.0, 10.0);
  bent.positions[3].y = 0.01f;
  add_object(scene, bent, 0);
  add_object(scene, make_plane(10.0, 10.0), 0, glm::translate(glm::dmat4(1.0), {0.0, -1.0, 0.0}));
  Mesh broken = make_sphere(0.5, 12, 6);
  broken.positions[5].x = std::numeric_limits<float>::quiet_NaN();
  add_object(scene, broken, 0, glm::translate(glm::dmat4(1.0), {0.0, 2.0, 0.0}));
  const SceneGeometry geometry = build_scene_geometry(scene);
  EXPECT_FALSE(geometry.objects[0].planar) << "one vertex 0.01 off the plane of a 10-unit floor";
  ASSERT_TRUE(geometry.objects[1].planar);
  Emitter e;
  e.position = {0, 5, 0};
  PlaneShadowTest planes;
  EXPECT_FALSE(planes.shadows_nothing(scene, geometry, 0, e));
  EXPECT_FALSE(planes.shadows_nothing(scene, geometry, 1, e)) << "a sphere with a NaN vertex above it";
}

// The records: a map face of a light above leaves the floor out, under the
// default bias.
TEST(ViewSetup, ShadowFacesLeaveOutAFloorThatShadowsNothing) {
  Scene scene = empty_scene(8, 8);
  add_object(scene, make_plane(10.0, 10.0), 0);
  add_object(scene, make_sphere(0.5, 12, 6), 0, glm::translate(glm::dmat4(1.0), {0.0, 0.5, 0.0}));
  const SceneGeometry geometry = build_scene_geometry(scene);
  FeaturePlan plan;
  ShadowSlot slot;
  slot.method = ShadowMethod::map;
  slot.emitter.position = {0, 5, 0};
  ShadowFace face;
  face.light_view = glm::lookAt(glm::dvec3(0, 5, 0), glm::dvec3(0.0), glm::dvec3(0, 0, -1));
  face.params = test_view(false);
  slot.faces.push_back(face);
  plan.shadows.slots.push_back(slot);
  const ViewLayout layout(plan);
  const std::vector<clr_ObjectXform> records = layout.object_records(scene, geometry, plan.shadows, glm::dmat4(1.0));
  EXPECT_EQ(records[layout.shadow_face(0) * 2 + 0].skip, 1u) << "the floor";
  EXPECT_EQ(records[layout.shadow_face(0) * 2 + 1].skip, 0u) << "the sphere";
  EXPECT_EQ(records[layout.camera() + 0].skip, 0u) << "the camera still draws the floor";
  // A scene's own bias asks for the map as it is (acne included).
  plan.shadows.slots[0].bias = 0.0;
  const ViewLayout biased(plan);
  EXPECT_EQ(biased.object_records(scene, geometry, plan.shadows, glm::dmat4(1.0))[biased.shadow_face(0) * 2].skip, 0u);
}

} // namespace
} // namespace clr::test
