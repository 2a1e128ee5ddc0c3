// Reference transparency: two emissive quads blended back to front over the
// background whatever the object/triangle order, method none (alpha ignored),
// max_layers, and an opaque surface in front hiding everything behind it.
#include "reference/reference_renderer.hpp"
#include "reference_test_util.hpp"

#include <gtest/gtest.h>

namespace clr::test {
namespace {

const glm::dvec3 kBg(0.1, 0.2, 0.3), kRed(1, 0, 0), kBlue(0, 0, 1);
constexpr double kAlphaRed = 0.4, kAlphaBlue = 0.7;

// Red quad at z = 1 (nearer the camera at z = 5), blue at z = 0, both
// covering the image centre; objects listed in `order`.
Scene two_quads(bool red_first) {
  Scene s = basic_scene(21, 21);
  s.image.background = glm::vec3(kBg);
  s.render.transparency = Transparency::linked_list;
  s.materials = {emissive(glm::vec3(kRed), kAlphaRed), emissive(glm::vec3(kBlue), kAlphaBlue)};
  Object red = object_of(quad({-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}, 0));
  Object blue = object_of(quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, 1));
  for (Object* o : {&red, &blue}) {
    o->transparent = true;
    o->cull = Cull::none;
    o->casts_shadows = false;
  }
  s.objects = red_first ? std::vector{red, blue} : std::vector{blue, red};
  return s;
}

glm::dvec3 over(const glm::dvec3& src, double alpha, const glm::dvec3& dst) {
  return alpha * src + (1.0 - alpha) * dst;
}

TEST(ReferenceTransparency, BlendsBackToFrontInAnyOrder) {
  const glm::dvec3 expect = over(kRed, kAlphaRed, over(kBlue, kAlphaBlue, kBg));
  for (bool red_first : {true, false}) {
    const FloatImage img = ref::render_reference(two_quads(red_first), {});
    const glm::dvec3 c = rgb(img, 10, 10);
    EXPECT_NEAR(c.x, expect.x, 1e-6);
    EXPECT_NEAR(c.y, expect.y, 1e-6);
    EXPECT_NEAR(c.z, expect.z, 1e-6);
    EXPECT_NEAR(img.at(0, 0, 2), kBg.z, 1e-7); // the corner sees only the background
  }
}

TEST(ReferenceTransparency, ReversedTriangleOrderWithinOneMesh) {
  // Both quads in one mesh, listed far-first and near-first.
  for (bool near_first : {true, false}) {
    Scene s = two_quads(true);
    auto mesh = std::make_shared<Mesh>();
    const Mesh& red = *s.objects[0].mesh;
    const Mesh& blue = *s.objects[1].mesh;
    const Mesh& first = near_first ? red : blue;
    const Mesh& second = near_first ? blue : red;
    mesh->positions = first.positions;
    mesh->positions.insert(mesh->positions.end(), second.positions.begin(), second.positions.end());
    mesh->normals.assign(8, glm::vec3(0, 0, 1));
    mesh->triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
    const std::uint32_t m0 = near_first ? 0 : 1, m1 = near_first ? 1 : 0;
    mesh->tri_material = {m0, m0, m1, m1};
    Object o = s.objects[0];
    o.mesh = mesh;
    s.objects = {o};
    const glm::dvec3 c = rgb(ref::render_reference(s, {}), 10, 10);
    const glm::dvec3 expect = over(kRed, kAlphaRed, over(kBlue, kAlphaBlue, kBg));
    EXPECT_NEAR(c.x, expect.x, 1e-6);
    EXPECT_NEAR(c.z, expect.z, 1e-6);
  }
}

TEST(ReferenceTransparency, MethodNoneMakesEverythingOpaque) {
  Scene s = two_quads(false);
  s.render.transparency = Transparency::none;
  const glm::dvec3 c = rgb(ref::render_reference(s, {}), 10, 10);
  EXPECT_NEAR(c.x, 1.0, 1e-7);
  EXPECT_NEAR(c.z, 0.0, 1e-7);
}

TEST(ReferenceTransparency, MaxLayersKeepsTheNearest) {
  ref::ReferenceOptions opts;
  opts.max_layers = 1;
  const glm::dvec3 c = rgb(ref::render_reference(two_quads(false), opts), 10, 10);
  const glm::dvec3 expect = over(kRed, kAlphaRed, kBg);
  EXPECT_NEAR(c.x, expect.x, 1e-6);
  EXPECT_NEAR(c.z, expect.z, 1e-6);
}

TEST(ReferenceTransparency, OpaqueSurfaceInFrontHidesTheRest) {
  Scene s = two_quads(true);
  s.materials.push_back(emissive({0, 1, 0}));
  s.objects.push_back(object_of(quad({-1, -1, 2}, {1, -1, 2}, {1, 1, 2}, {-1, 1, 2}, 2)));
  const glm::dvec3 c = rgb(ref::render_reference(s, {}), 10, 10);
  EXPECT_NEAR(c.y, 1.0, 1e-7);
  EXPECT_NEAR(c.x, 0.0, 1e-7);
}

TEST(ReferenceTransparency, BackFacesCulledOnlyWhereAsked) {
  Scene s = basic_scene(21, 21);
  s.materials = {matte(glm::vec3(1.0f))};
  // Facing away from the camera (clockwise as seen from +z).
  s.objects = {object_of(quad({-1, 1, 0}, {1, 1, 0}, {1, -1, 0}, {-1, -1, 0}))};
  s.lights = {directional({0, 0, -1}, 0.5f)};
  EXPECT_EQ(ref::render_reference(s, {}).at(10, 10, 0), 0.0f); // culled: background
  s.objects[0].cull = Cull::none;
  // Drawn, and lit with the flipped normal (towards the camera and the light).
  EXPECT_NEAR(ref::render_reference(s, {}).at(10, 10, 0), 0.5, 1e-6);
}

} // namespace
} // namespace clr::test
