// End to end on small scenes with known answers: the whole pipeline through
// clr::Renderer, compared with analytic expectations and with the exact
// double-precision reference renderer (host/reference).
#include "clraster/clraster.hpp"
#include "reference/reference_renderer.hpp"
#include "scene/scene_error.hpp"
#include "support/reference_compare.hpp"
#include "support/scene_builder.hpp"

#include <gtest/gtest.h>
#include <map>

namespace clr::test {
namespace {

// The pixel whose centre is nearest to where view-space direction `p` projects.
glm::ivec2 project_to_pixel(const Scene& s, glm::dvec3 world) {
  glm::dvec3 f = glm::normalize(s.camera.target - s.camera.eye);
  glm::dvec3 r = glm::normalize(glm::cross(f, s.camera.up)), u = glm::cross(r, f);
  glm::dvec3 d = world - s.camera.eye;
  double t = std::tan(glm::radians(s.camera.fov_y_deg) / 2);
  double aspect = double(s.image.width) / s.image.height;
  double ndc_x = glm::dot(d, r) / glm::dot(d, f) / (t * aspect), ndc_y = glm::dot(d, u) / glm::dot(d, f) / t;
  return {int(std::floor((ndc_x + 1) / 2 * s.image.width)), int(std::floor((1 - ndc_y) / 2 * s.image.height))};
}

Scene lit_sphere_scene(glm::dvec3 centre) {
  Scene s = empty_scene(96, 72);
  Material m;
  m.kd = glm::vec3(0.5f);
  m.ka = glm::vec3(0.1f);
  m.ks = glm::vec3(0.5f);
  m.ns = 40;
  int mat = add_material(s, m);
  add_object(s, make_sphere(1.0, 96, 48), mat, glm::translate(glm::dmat4(1.0), centre));
  s.lights.push_back(point_light(s.camera.eye, 25.0f)); // at the eye: l = v everywhere
  return s;
}

TEST(EndToEnd, BrightestPixelOfLitSphereIsTheAnalyticHighlight) {
  for (glm::dvec3 centre : {glm::dvec3(0, 0, 0), glm::dvec3(0.8, -0.5, -1)}) {
    Scene s = lit_sphere_scene(centre);
    Image img = render(s);
    glm::ivec2 best{0, 0};
    float best_v = -1;
    for (int y = 0; y < img.h; ++y)
      for (int x = 0; x < img.w; ++x)
        if (float v = img.at(x, y).r; v > best_v) {
          best_v = v;
          best = {x, y};
        }
    // With the light at the eye the highlight is where the normal points at
    // the eye: the sphere point nearest to it.
    glm::dvec3 peak = centre + glm::normalize(s.camera.eye - centre);
    glm::ivec2 want = project_to_pixel(s, peak);
    EXPECT_LE(std::abs(best.x - want.x), 1) << "centre " << centre.x << "," << centre.y;
    EXPECT_LE(std::abs(best.y - want.y), 1) << "centre " << centre.x << "," << centre.y;
  }
}

TEST(EndToEnd, BackgroundPixelsStayBackground) {
  Scene s = lit_sphere_scene({0, 0, 0});
  Image img = render(s);
  for (glm::ivec2 p : {glm::ivec2(0, 0), glm::ivec2(95, 0), glm::ivec2(0, 71), glm::ivec2(95, 71)})
    EXPECT_EQ(img.at(p.x, p.y), s.image.background) << p.x << "," << p.y;
}

// A small lit sphere at (x, 0, 0), in front of empty_scene's camera.
Scene small_sphere_at(double x) {
  Scene s = empty_scene(128, 64);
  Material m;
  m.kd = glm::vec3(0.6f);
  m.ka = glm::vec3(0.2f);
  m.ks = glm::vec3(0.3f);
  m.ns = 20;
  int mat = add_material(s, m);
  add_object(s, make_sphere(0.4, 48, 24), mat, glm::translate(glm::dmat4(1.0), glm::dvec3(x, 0, 0)));
  s.lights.push_back(point_light(s.camera.eye, 25.0f));
  return s;
}

glm::vec3 pixel(const RenderResult& r, glm::ivec2 p) {
  std::size_t i = (std::size_t(p.y) * r.width + p.x) * 3;
  return {r.rgb[i], r.rgb[i + 1], r.rgb[i + 2]};
}

// A scene assembled in memory with a material index past its materials is a
// one-line error before anything is uploaded: the kernels would read past the
// material array (garbage, NaN), and the test that once did so passed or failed
// with whatever the heap held.
TEST(EndToEnd, InMemorySceneWithAMaterialPastTheMaterialsIsAnError) {
  Scene s = small_sphere_at(0.0);
  s.objects[0].material_override = std::int32_t(s.materials.size());
  Renderer r;
  try {
    r.render(s);
    FAIL() << "rendered a scene with an out-of-range material";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("objects[0]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ref::render_reference(s, ref::ReferenceOptions{}), SceneError);
}

// The visibility buffer's tile state (kernels/raster.cl): a tile whose keys
// are all CLEAR is not stored again by the raster.
// A renderer that drew the sphere on the left, then renders it on the right
// (and back), must give a fresh renderer's image in every frame: the tiles
// the sphere left are background again, the tiles it reached are shaded.
TEST(EndToEnd, SurfacesMovedAwayLeaveNothingBehind) {
  Scene left = small_sphere_at(-1.8), right = small_sphere_at(1.8);
  glm::ivec2 left_px = project_to_pixel(left, {-1.8, 0, 0}), right_px = project_to_pixel(right, {1.8, 0, 0});
  const glm::vec3 background = left.image.background;
  Renderer fresh;
  RenderResult want_right = fresh.render(right), want_left = fresh.render(left);
  ASSERT_EQ(pixel(want_right, left_px), background);
  ASSERT_NE(pixel(want_right, right_px), background);
  Renderer reused;
  reused.render(left);
  for (const Scene* s : {&right, &left, &right}) {
    reused.prepare(*s);
    for (int frame = 0; frame < 2; ++frame) {
      RenderResult got = reused.render_frame(nullptr);
      ASSERT_EQ(got.rgb, (s == &right ? want_right : want_left).rgb) << "frame " << frame;
    }
  }
}

TEST(EndToEnd, TriangleBehindTheCameraDrawsNothing) {
  Scene s = empty_scene(64, 48);
  Material m;
  m.ke = glm::vec3(1.0f);
  int mat = add_material(s, m);
  // A plane behind the eye (camera at z = 5 looking at -z), facing it.
  add_object(s, make_plane(4, 4), mat,
             glm::rotate(glm::translate(glm::dmat4(1.0), {0, 0, 8}), glm::radians(90.0), glm::dvec3(1, 0, 0)));
  s.objects.back().cull = Cull::none;
  Image img = render(s);
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x)
      ASSERT_EQ(img.at(x, y), s.image.background) << x << "," << y;
}

Scene mixed_lights_scene(Reflection reflection) {
  Scene s = empty_scene(80, 60);
  s.camera.eye = {0.5, 2.0, 5.0};
  s.camera.target = {0, 0.3, 0};
  s.render.reflection = reflection;
  Material ball;
  ball.kd = glm::vec3(0.7f, 0.3f, 0.2f);
  ball.ka = glm::vec3(0.2f);
  ball.ks = glm::vec3(0.6f);
  ball.ns = 60;
  Material floor;
  floor.kd = glm::vec3(0.4f, 0.5f, 0.6f);
  floor.ks = glm::vec3(0.2f);
  floor.ns = 8;
  add_object(s, make_sphere(0.8, 64, 32), add_material(s, ball), glm::translate(glm::dmat4(1.0), {0, 0.8, 0}));
  add_object(s, make_plane(6, 6), add_material(s, floor));
  s.lights.push_back(ambient_light(0.1f));
  s.lights.push_back(point_light({2, 3, 2}, 12.0f, {1.0f, 0.9f, 0.8f}));
  s.lights.push_back(directional_light({-1, -2, -0.5}, 0.5f, {0.7f, 0.8f, 1.0f}));
  return s;
}

// The camera-dependent records (view-space lights, object transforms) are
// written only when they differ from what the buffers hold: a renderer whose
// camera stays, moves, stays and moves back must give a fresh renderer's
// image for the camera of every frame.
TEST(EndToEnd, CameraStillOrMovingGivesEachCamerasImage) {
  Scene s = mixed_lights_scene(Reflection::phong);
  Camera a = s.camera, b = s.camera;
  b.eye = {-1.5, 1.2, 4.0};
  std::map<const Camera*, std::vector<float>> want;
  for (const Camera* c : {&a, &b}) {
    Renderer fresh;
    fresh.prepare(s);
    want[c] = fresh.render_frame(c).rgb;
  }
  ASSERT_NE(want[&a], want[&b]);
  Renderer r;
  r.prepare(s);
  const Camera* frames[] = {&a, &a, &b, &b, &a, &b};
  for (int f = 0; f < 6; ++f)
    EXPECT_EQ(r.render_frame(frames[f]).rgb, want[frames[f]]) << "frame " << f << (frames[f] == &a ? " (a)" : " (b)");
}

// Tolerance: float32 shading (16-lane fast log2/exp2, rel. error ~1e-7) on
// interpolated normals of a tessellated sphere vs the reference's
// double-precision evaluation at the exact hit: 2e-4 absolute in linear colour.
TEST(EndToEnd, PhongShadingMatchesDoubleReference) {
  Scene s = mixed_lights_scene(Reflection::phong);
  float err = max_interior_error(s, render(s), ref::ReferenceOptions{});
  RecordProperty("max_error", std::to_string(err));
  EXPECT_LT(err, 2e-4f);
}

TEST(EndToEnd, BlinnPhongShadingMatchesDoubleReference) {
  Scene s = mixed_lights_scene(Reflection::blinn_phong);
  float err = max_interior_error(s, render(s), ref::ReferenceOptions{});
  RecordProperty("max_error", std::to_string(err));
  EXPECT_LT(err, 2e-4f);
}

} // namespace
} // namespace clr::test
