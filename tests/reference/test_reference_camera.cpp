// Reference cameras and AOVs: orthographic and perspective framing of a quad
// of known size, near/far clipping, 2x2 supersampling of a half-covered
// pixel, and the depth, normal, albedo and triangle-id AOVs.
#include "reference/reference_renderer.hpp"
#include "reference_test_util.hpp"

#include <gtest/gtest.h>

namespace clr::test {
namespace {

// A white emissive square [-1, 1]^2 at z = 0.
Scene square_scene(int w, int h) {
  Scene s = basic_scene(w, h);
  s.materials = {emissive(glm::vec3(1.0f))};
  s.objects = {object_of(quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}))};
  return s;
}

int covered_in_row(const FloatImage &img, int y) {
  int n = 0;
  for (int x = 0; x < img.width; ++x)
    n += img.at(x, y, 0) > 0.5f;
  return n;
}

TEST(ReferenceCamera, OrthographicFramesTheSquareExactly) {
  Scene s = square_scene(80, 40);
  s.camera.projection = Projection::orthographic;
  s.camera.ortho_height = 4.0; // 8 x 4 world units: the square spans 20 x 20 pixels
  const FloatImage img = ref::render_reference(s, {});
  EXPECT_EQ(covered_in_row(img, 20), 20);
  EXPECT_GT(img.at(30, 10, 0), 0.5f); // first covered column 30, first row 10
  EXPECT_LT(img.at(29, 10, 0), 0.5f);
  EXPECT_LT(img.at(30, 9, 0), 0.5f);
  EXPECT_GT(img.at(49, 29, 0), 0.5f);
  EXPECT_LT(img.at(50, 29, 0), 0.5f);
}

TEST(ReferenceCamera, PerspectiveFieldOfView) {
  // fov 90 at distance 5: the view is 10 units high; the square covers 2/10 of 64 px.
  Scene s = square_scene(64, 64);
  s.camera.fov_y_deg = 90;
  const FloatImage img = ref::render_reference(s, {});
  const double expect = 64.0 * 2.0 / 10.0;
  EXPECT_NEAR(covered_in_row(img, 32), expect, 1.0);
}

TEST(ReferenceCamera, NearAndFarClip) {
  Scene s = square_scene(16, 16);
  s.camera.far = 4.9; // the square is at depth 5
  EXPECT_EQ(ref::render_reference(s, {}).at(8, 8, 0), 0.0f);
  s.camera.far = 100;
  s.camera.near = 5.1;
  EXPECT_EQ(ref::render_reference(s, {}).at(8, 8, 0), 0.0f);
  s.camera.near = 4.9;
  EXPECT_EQ(ref::render_reference(s, {}).at(8, 8, 0), 1.0f);
}

TEST(ReferenceCamera, SupersamplingBoxFiltersCoverage) {
  // Orthographic, 1 pixel = 0.1 units; the square's right edge x = 1 runs
  // through the centre of pixel column 60 (centre x = 1.0).
  Scene s = square_scene(100, 20);
  s.camera.projection = Projection::orthographic;
  s.camera.ortho_height = 2.0;
  s.objects[0] = object_of(quad({-1, -1, 0}, {1.0f, -1, 0}, {1.0f, 1, 0}, {-1, 1, 0}));
  s.camera.eye = {-1.05, 0, 5};
  s.camera.target = {-1.05, 0, 0};
  ref::ReferenceOptions opts;
  opts.samples = 4;
  const FloatImage img = ref::render_reference(s, opts);
  // Pixel 70 spans x in [1.0 - 0.05 + ...]: compute from the camera instead.
  // Column c covers world x in [-1.05 - 5 + 0.1 c, -1.05 - 5 + 0.1 (c + 1)].
  const int c = 70; // [0.95, 1.05]: half covered
  EXPECT_NEAR(img.at(c, 10, 0), 0.5, 1e-6);
  EXPECT_NEAR(img.at(c - 1, 10, 0), 1.0, 1e-6);
  EXPECT_NEAR(img.at(c + 1, 10, 0), 0.0, 1e-6);
}

TEST(ReferenceCamera, DepthNormalAlbedoAndTriangleIdAovs) {
  Scene s = square_scene(16, 16);
  s.materials[0].kd = {0.25f, 0.5f, 0.75f};
  s.objects.insert(s.objects.begin(), object_of(floor_quad(0.1f, -50.0f))); // 2 triangles before
  ref::ReferenceOptions opts;
  opts.aov = ref::Aov::depth;
  EXPECT_NEAR(ref::render_reference(s, opts).at(8, 8, 0), 5.0, 1e-6);
  EXPECT_EQ(ref::render_reference(s, opts).at(0, 0, 0), 0.0f); // no surface
  opts.aov = ref::Aov::normal;                                 // view-space +z -> (0.5, 0.5, 1)
  const FloatImage n = ref::render_reference(s, opts);
  EXPECT_NEAR(n.at(8, 8, 0), 0.5, 1e-6);
  EXPECT_NEAR(n.at(8, 8, 2), 1.0, 1e-6);
  opts.aov = ref::Aov::albedo;
  EXPECT_NEAR(ref::render_reference(s, opts).at(8, 8, 2), 0.75, 1e-7);
  opts.aov = ref::Aov::triangle_id;
  const FloatImage id = ref::render_reference(s, opts);
  // The square's triangles have global ids 2 and 3: codes 3 and 4 in red.
  const float r = id.at(8, 8, 0) * 255.0f;
  EXPECT_TRUE(std::abs(r - 3.0f) < 1e-3f || std::abs(r - 4.0f) < 1e-3f) << r;
  EXPECT_EQ(id.at(8, 8, 1), 0.0f);
  EXPECT_EQ(id.at(0, 0, 0), 0.0f);
}

TEST(ReferenceCamera, AovNamesRoundTrip) {
  for (ref::Aov a : {ref::Aov::color, ref::Aov::normal, ref::Aov::depth, ref::Aov::albedo,
                     ref::Aov::diffuse, ref::Aov::specular, ref::Aov::ambient, ref::Aov::emission,
                     ref::Aov::shadow, ref::Aov::triangle_id})
    EXPECT_EQ(ref::parse_aov(ref::aov_name(a)), a);
  EXPECT_FALSE(ref::parse_aov("bogus"));
}

TEST(ReferenceCamera, RejectsNonSquareSampleCounts) {
  Scene s = square_scene(4, 4);
  ref::ReferenceOptions opts;
  opts.samples = 3;
  EXPECT_THROW(ref::render_reference(s, opts), std::invalid_argument);
}

} // namespace
} // namespace clr::test
