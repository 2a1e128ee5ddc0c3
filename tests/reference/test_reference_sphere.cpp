// Reference renderer vs closed forms on a finely tessellated unit sphere:
// Lambert under a head-on directional light (perspective camera), and the
// Phong / Blinn-Phong highlights with the light at the viewer (orthographic).
#include "reference/reference_renderer.hpp"
#include "reference_test_util.hpp"

#include <gtest/gtest.h>

namespace clr::test {
namespace {

constexpr int kSize = 97; // odd: the centre pixel's ray is the optical axis

Scene sphere_scene(const Material& m, glm::dvec3 eye = {0, 0, 5}) {
  Scene s = basic_scene(kSize, kSize, eye, 30);
  s.image.background = glm::vec3(0.25f);
  s.materials = {m};
  s.objects = {object_of(uv_sphere(1.0, 256, 128))};
  return s;
}

// The analytic unit sphere's hit along a unit ray, if any, with dot(n, -dir).
bool sphere_hit(const glm::dvec3& o, const glm::dvec3& d, glm::dvec3& p) {
  const double b = glm::dot(o, d), c = glm::dot(o, o) - 1.0, disc = b * b - c;
  if (disc < 0.0)
    return false;
  p = o + (-b - std::sqrt(disc)) * d;
  return true;
}

TEST(ReferenceSphere, LambertUnderHeadOnDirectionalLight) {
  Scene s = sphere_scene(matte({0.8f, 0.5f, 0.2f}));
  s.lights = {directional({0, 0, -1}, 1.5f)};
  const FloatImage img = ref::render_reference(s, {});
  ASSERT_EQ(img.width, kSize);
  // Centre pixel: n = l, so I = kd * I_l exactly (up to the tessellation).
  const glm::dvec3 centre = rgb(img, kSize / 2, kSize / 2);
  EXPECT_NEAR(centre.x, 0.8 * 1.5, 1e-4);
  EXPECT_NEAR(centre.y, 0.5 * 1.5, 1e-4);
  EXPECT_NEAR(centre.z, 0.2 * 1.5, 1e-4);
  EXPECT_NEAR(img.at(0, 0, 0), 0.25, 1e-7); // background in the corner

  const double half = std::tan(15.0 * std::numbers::pi / 180.0);
  int compared = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const glm::dvec3 o(0, 0, 5);
      const glm::dvec3 d = glm::normalize(
          glm::dvec3((2.0 * (x + 0.5) / kSize - 1.0) * half, (1.0 - 2.0 * (y + 0.5) / kSize) * half, -1));
      glm::dvec3 p;
      if (!sphere_hit(o, d, p) || glm::dot(p, -d) < 0.3)
        continue; // miss, or near the silhouette the facets shift the hit too much
      const double expect = 0.8 * 1.5 * std::max(0.0, p.z);
      EXPECT_NEAR(img.at(x, y, 0), expect, 1e-3) << x << "," << y;
      ++compared;
    }
  EXPECT_GT(compared, 2000);
}

// Orthographic camera and directional light both along +z: v = l = (0, 0, 1),
// so Phong's v.r = 2 n_z^2 - 1 and Blinn's n.h = n_z.
void check_highlight(Reflection reflection) {
  Scene s = sphere_scene(matte(glm::vec3(0.0f), glm::vec3(1.0f), 8.0f));
  s.camera.projection = Projection::orthographic;
  s.camera.ortho_height = 2.5;
  s.lights = {directional({0, 0, -1}, 2.0f)};
  s.render.reflection = reflection;
  const FloatImage img = ref::render_reference(s, {});
  int compared = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const double wx = (2.0 * (x + 0.5) / kSize - 1.0) * 1.25;
      const double wy = (1.0 - 2.0 * (y + 0.5) / kSize) * 1.25;
      const double r2 = wx * wx + wy * wy;
      if (r2 > 0.95)
        continue;
      const double nz = std::sqrt(1.0 - r2);
      const double base = reflection == Reflection::phong ? std::max(0.0, 2 * nz * nz - 1) : nz;
      EXPECT_NEAR(img.at(x, y, 1), 2.0 * std::pow(base, 8.0), 3e-3) << x << "," << y;
      ++compared;
    }
  EXPECT_GT(compared, 3000);
}

TEST(ReferenceSphere, PhongHighlightClosedForm) {
  check_highlight(Reflection::phong);
}
TEST(ReferenceSphere, BlinnHighlightClosedForm) {
  check_highlight(Reflection::blinn_phong);
}

TEST(ReferenceSphere, FlatAndIdealDiffer) {
  Scene s = sphere_scene(matte({1, 1, 1}));
  s.lights = {directional({0, 0, -1})};
  s.objects[0] = object_of(uv_sphere(1.0, 16, 8), Shading::flat);
  const FloatImage flat = ref::render_reference(s, {});
  ref::ReferenceOptions ideal;
  ideal.follow_shading_model = false;
  const FloatImage exact = ref::render_reference(s, ideal);
  // The ideal is smooth: the centre pixel is ~1; flat facets are not.
  EXPECT_NEAR(exact.at(kSize / 2, kSize / 2, 0), 1.0, 1e-2);
  double max_diff = 0;
  for (std::size_t i = 0; i < flat.pixels.size(); ++i)
    max_diff = std::max(max_diff, double(std::abs(flat.pixels[i] - exact.pixels[i])));
  EXPECT_GT(max_diff, 0.02);
}

} // namespace
} // namespace clr::test
