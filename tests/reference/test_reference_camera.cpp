// Reference cameras and AOVs: orthographic and perspective framing of a quad
// of known size, near/far clipping, 2x2 supersampling of a half-covered
// pixel, and the depth, normal, albedo and triangle-id AOVs.
#include "reference/reference_renderer.hpp"
#include "reference_test_util.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace clr::test {
namespace {

// A white emissive square [-1, 1]^2 at z = 0.
Scene square_scene(int w, int h) {
  Scene s = basic_scene(w, h);
  s.materials = {emissive(glm::vec3(1.0f))};
  s.objects = {object_of(quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}))};
  return s;
}

int covered_in_row(const FloatImage& img, int y) {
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

// Pixel centres i + j = 15 of a 16 x 16 orthographic view lie exactly on the
// quad's diagonal: the top-left rule gives each to exactly one triangle, the
// lower-right one (interior to the edge's right in image space), as in the rasterizer.
TEST(ReferenceCamera, SharedEdgeSamplesBelongToOneTriangle) {
  Scene s = square_scene(16, 16);
  s.camera.projection = Projection::orthographic;
  s.camera.ortho_height = 2.0;
  ref::ReferenceOptions opts;
  opts.aov = ref::Aov::triangle_id;
  const FloatImage id = ref::render_reference(s, opts);
  for (int i = 0; i < 16; ++i) {
    const int j = 15 - i;
    EXPECT_NEAR(id.at(i, j, 0) * 255.0f, 1.0f, 1e-3f) << i; // triangle 0 (p0 p1 p2), code 1
  }
  EXPECT_NEAR(id.at(2, 2, 0) * 255.0f, 2.0f, 1e-3f);   // upper left: triangle 1
  EXPECT_NEAR(id.at(13, 13, 0) * 255.0f, 1.0f, 1e-3f); // lower right: triangle 0
  // A transparent quad is blended once on the diagonal too.
  s.render.transparency = Transparency::linked_list;
  s.materials[0].alpha = 0.5f;
  s.objects[0].transparent = true;
  const FloatImage c = ref::render_reference(s, {});
  for (float v : c.pixels)
    ASSERT_FLOAT_EQ(v, 0.5f);
}

// render.perspective_correct = false: gouraud colours interpolate linearly in
// screen space (weights from the projected vertices), true: perspective-correct.
TEST(ReferenceCamera, ScreenLinearInterpolationWithoutPerspectiveCorrection) {
  const glm::dvec3 p[3] = {{-2, -1, -3}, {2, -1, 1}, {0, 1.5, -1}};
  const glm::dvec3 n[3] = {{0, 0, 1}, {0.8, 0, 0.6}, {0, -0.6, 0.8}};
  auto mesh = std::make_shared<Mesh>();
  for (int i = 0; i < 3; ++i) {
    mesh->positions.push_back(glm::vec3(p[i]));
    mesh->normals.push_back(glm::vec3(n[i]));
  }
  mesh->triangles = {{0, 1, 2}};
  mesh->tri_material = {0};
  Scene s = basic_scene(64, 64);
  s.materials = {matte(glm::vec3(1.0f))};
  s.objects = {object_of(mesh, Shading::gouraud)};
  s.lights = {directional({0, 0, -1})}; // vertex colours n_i.z
  s.render.perspective_correct = false;
  const FloatImage linear = ref::render_reference(s, {});
  s.render.perspective_correct = true;
  const FloatImage correct = ref::render_reference(s, {});
  const double t = std::tan(22.5 * std::numbers::pi / 180.0);
  glm::dvec2 q[3];
  for (int i = 0; i < 3; ++i) { // project: camera at z = 5 looking down -z
    const double depth = 5.0 - p[i].z;
    q[i] = {(p[i].x / depth / t + 1.0) * 32.0, (1.0 - p[i].y / depth / t) * 32.0};
  }
  const auto area = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
  };
  double max_gap = 0;
  for (auto [px, py] : {std::pair{30, 36}, std::pair{36, 40}, std::pair{28, 30}}) {
    const glm::dvec2 c(px + 0.5, py + 0.5);
    const double total = area(q[0], q[1], q[2]);
    const double l0 = area(c, q[1], q[2]) / total, l1 = area(q[0], c, q[2]) / total;
    const double expect = l0 * n[0].z + l1 * n[1].z + (1.0 - l0 - l1) * n[2].z;
    ASSERT_GT(std::min({l0, l1, 1.0 - l0 - l1}), 0.0) << px << "," << py; // inside
    EXPECT_NEAR(linear.at(px, py, 0), expect, 1e-6) << px << "," << py;
    max_gap = std::max(max_gap, std::abs(double(correct.at(px, py, 0)) - expect));
  }
  EXPECT_GT(max_gap, 1e-3); // perspective-correct interpolation differs
}

TEST(ReferenceCamera, LightOnTheSurfaceGivesNoNan) {
  Scene s = square_scene(8, 8);
  s.materials[0] = matte(glm::vec3(1.0f), glm::vec3(1.0f));
  s.lights = {point_light({0, 0, 0}, 1.0f)}; // on the quad, at its centre
  for (float v : ref::render_reference(s, {}).pixels)
    ASSERT_TRUE(std::isfinite(v));
}

// Re-centring keeps precision: the same scene moved 1e5 units away renders the same.
TEST(ReferenceCamera, LargeWorldOffsetKeepsPrecision) {
  Scene s = basic_scene(48, 48, {0, 3, 5});
  s.materials = {matte(glm::vec3(1.0f), glm::vec3(0.5f), 20.0f)};
  s.objects = {object_of(floor_quad(3.0f)), object_of(box({-0.5f, 0, -0.5f}, {0.5f, 1, 0.5f}))};
  Light l = point_light({1, 3, 1}, 8.0f);
  l.shadow.method = ShadowMethod::volume;
  s.lights = {l};
  const FloatImage near_origin = ref::render_reference(s, {});
  const glm::dvec3 offset(1e5, -2e4, 3e4);
  Scene far = s;
  far.camera.eye += offset;
  far.camera.target += offset;
  far.lights[0].position += offset;
  for (Object& o : far.objects)
    o.model = glm::translate(glm::dmat4(1.0), offset);
  const FloatImage moved = ref::render_reference(far, {});
  int differing = 0;
  for (std::size_t i = 0; i < moved.pixels.size(); ++i)
    differing += std::abs(moved.pixels[i] - near_origin.pixels[i]) > 1e-3f;
  EXPECT_LE(differing, 6); // at most a stray edge pixel or two (float vertices)
}

TEST(ReferenceCamera, AovNamesRoundTrip) {
  for (ref::Aov a :
       {ref::Aov::color, ref::Aov::normal, ref::Aov::depth, ref::Aov::albedo, ref::Aov::diffuse, ref::Aov::specular,
        ref::Aov::ambient, ref::Aov::emission, ref::Aov::shadow, ref::Aov::triangle_id})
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
