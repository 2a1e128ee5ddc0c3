// Reference renderer vs closed forms for the light models on a flat floor
// seen from straight above (orthographic): inverse-square point falloff,
// general attenuation, the spot cone and exponent, ns = 0, Phong == Blinn at
// the mirror point, ambient + emission, and flat / gouraud evaluation points.
#include "reference/reference_renderer.hpp"
#include "reference_test_util.hpp"

#include <gtest/gtest.h>

namespace clr::test {
namespace {

constexpr int kW = 64, kH = 48;

// A white Lambert floor (kd = 1) of half-size 10 under a top-down camera that
// sees 8 x 6 world units.
Scene floor_scene(const Material& m = matte(glm::vec3(1.0f))) {
  Scene s = basic_scene(kW, kH);
  top_down_ortho(s, 6.0);
  s.materials = {m};
  s.objects = {object_of(floor_quad(10.0f))};
  return s;
}

TEST(ReferenceLights, PointLightInverseSquareFalloff) {
  Scene s = floor_scene();
  const double h = 2.0, intensity = 7.0;
  s.lights = {point_light({0.3, h, -0.2}, static_cast<float>(intensity))};
  const FloatImage img = ref::render_reference(s, {});
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const glm::dvec2 q = top_down_point(s, x, y);
      const glm::dvec3 to_light = glm::dvec3(0.3, h, -0.2) - glm::dvec3(q.x, 0.0, q.y);
      const double dist = glm::length(to_light);
      const double expect = intensity * (h / dist) / (dist * dist); // cos(theta) / s^2
      ASSERT_NEAR(img.at(x, y, 0), expect, 1e-6 * expect) << x << "," << y;
    }
}

TEST(ReferenceLights, AttenuationCoefficients) {
  Scene s = floor_scene();
  Light l = point_light({0, 3, 0}, 10.0f);
  l.attenuation = {1.0, 0.5, 0.25};
  s.lights = {l};
  const FloatImage img = ref::render_reference(s, {});
  const glm::dvec2 q = top_down_point(s, 40, 30);
  const double dist = std::sqrt(q.x * q.x + q.y * q.y + 9.0);
  const double expect = 10.0 * (3.0 / dist) / (1.0 + 0.5 * dist + 0.25 * dist * dist);
  EXPECT_NEAR(img.at(40, 30, 1), expect, 1e-6);
}

TEST(ReferenceLights, SpotConeAndExponent) {
  Scene s = floor_scene();
  Light l = point_light({0, 2, 0}, 4.0f);
  l.type = LightType::spot;
  l.direction = {0, -1, 0};
  l.cutoff_deg = 30;
  l.exponent = 3;
  s.lights = {l};
  const FloatImage img = ref::render_reference(s, {});
  const double cos_cut = std::cos(30.0 * std::numbers::pi / 180.0);
  int inside = 0, outside = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const glm::dvec2 q = top_down_point(s, x, y);
      const double dist = std::sqrt(q.x * q.x + q.y * q.y + 4.0);
      const double cos_phi = 2.0 / dist; // angle to the downward axis
      if (cos_phi >= cos_cut) {
        const double expect = 4.0 * std::pow(cos_phi, 3.0) * cos_phi / (dist * dist);
        ASSERT_NEAR(img.at(x, y, 2), expect, 1e-6) << x << "," << y;
        ++inside;
      } else {
        ASSERT_EQ(img.at(x, y, 2), 0.0f) << x << "," << y;
        ++outside;
      }
    }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 100);
}

// ns = 0: spec = max(0, .)^0 = 1 wherever n.l > 0, even where v.r < 0 or n.h < 0.
TEST(ReferenceLights, ShininessZeroGivesFullSpecularWhereLit) {
  for (Reflection r : {Reflection::phong, Reflection::blinn_phong}) {
    Scene s = floor_scene(matte(glm::vec3(0.0f), glm::vec3(1.0f), 0.0f));
    s.render.reflection = r;
    s.lights = {directional({1, -0.2, 0}, 0.5f)}; // grazing: v.r < 0 everywhere
    const FloatImage img = ref::render_reference(s, {});
    for (float v : img.pixels)
      ASSERT_FLOAT_EQ(v, 0.5f);
    s.lights = {directional({0, 1, 0}, 0.5f)}; // from below: n.l < 0, no specular
    const FloatImage dark = ref::render_reference(s, {});
    for (float v : dark.pixels)
      ASSERT_EQ(v, 0.0f);
  }
}

// At the mirror point v = r and h = n: both models give spec = 1 for any ns.
TEST(ReferenceLights, PhongEqualsBlinnAtMirrorPoint) {
  FloatImage out[2];
  for (int i = 0; i < 2; ++i) {
    Scene s = basic_scene(33, 33, {3, 2, 0}, 20); // odd size: centre ray hits the origin
    s.materials = {matte(glm::vec3(0.0f), glm::vec3(1.0f), 500.0f)};
    s.objects = {object_of(floor_quad(10.0f))};
    Light l = point_light({-3, 2, 0}, 0.75f);
    l.attenuation = {1, 0, 0};
    s.lights = {l};
    s.render.reflection = i == 0 ? Reflection::phong : Reflection::blinn_phong;
    out[i] = ref::render_reference(s, {});
  }
  EXPECT_NEAR(out[0].at(16, 16, 0), 0.75, 1e-9);
  EXPECT_NEAR(out[1].at(16, 16, 0), 0.75, 1e-9);
  // Away from it the two differ (Phong's lobe is narrower).
  EXPECT_LT(out[0].at(16, 10, 0), out[1].at(16, 10, 0));
}

TEST(ReferenceLights, AmbientSumsAndEmission) {
  Material m = matte(glm::vec3(0.5f));
  m.ka = {0.2f, 0.4f, 0.6f};
  m.ke = {0.05f, 0.0f, 0.1f};
  Scene s = floor_scene(m);
  Light a1, a2;
  a1.type = a2.type = LightType::ambient;
  a1.color = glm::vec3(0.5f);
  a2.color = {1.0f, 0.0f, 0.5f};
  a2.intensity = 0.5f;
  s.lights = {a1, a2};
  const FloatImage img = ref::render_reference(s, {});
  // I_a = (1.0, 0.5, 0.75)
  EXPECT_NEAR(img.at(5, 5, 0), 0.05 + 0.2 * 1.0, 1e-7);
  EXPECT_NEAR(img.at(5, 5, 1), 0.0 + 0.4 * 0.5, 1e-7);
  EXPECT_NEAR(img.at(5, 5, 2), 0.1 + 0.6 * 0.75, 1e-7);
}

// One big triangle seen from above under a close point light: flat gives the
// centroid's value everywhere, gouraud the barycentric blend of the vertices'.
TEST(ReferenceLights, FlatAndGouraudEvaluationPoints) {
  const glm::dvec3 a(-3, 0, 2), b(3, 0, 2), c(0, 0, -2.5), light(1, 1, 0);
  auto mesh = std::make_shared<Mesh>();
  mesh->positions = {glm::vec3(a), glm::vec3(b), glm::vec3(c)};
  mesh->normals.assign(3, glm::vec3(0, 1, 0));
  mesh->triangles = {{0, 1, 2}};
  mesh->tri_material = {0};
  const auto lambert = [&](const glm::dvec3& p) {
    const glm::dvec3 d = light - p;
    const double s2 = glm::dot(d, d);
    return 3.0 * (d.y / std::sqrt(s2)) / s2;
  };
  Scene s = floor_scene();
  s.lights = {point_light(light, 3.0f)};
  s.objects = {object_of(mesh, Shading::flat)};
  const FloatImage flat = ref::render_reference(s, {});
  const double centroid = lambert((a + b + c) / 3.0);
  EXPECT_NEAR(flat.at(32, 24, 0), centroid, 1e-6);
  EXPECT_NEAR(flat.at(20, 30, 0), centroid, 1e-6);

  s.objects = {object_of(mesh, Shading::gouraud)};
  const FloatImage gouraud = ref::render_reference(s, {});
  for (auto [px, py] : {std::pair{32, 24}, std::pair{20, 30}, std::pair{40, 20}}) {
    const glm::dvec2 q = top_down_point(s, px, py);
    // Barycentrics of (q.x, q.y) in the xz triangle.
    const glm::dvec2 pa(a.x, a.z), pb(b.x, b.z), pc(c.x, c.z), pq(q.x, q.y);
    const auto area = [](glm::dvec2 u, glm::dvec2 v, glm::dvec2 w) {
      return (v.x - u.x) * (w.y - u.y) - (w.x - u.x) * (v.y - u.y);
    };
    const double total = area(pa, pb, pc);
    const double wa = area(pq, pb, pc) / total, wb = area(pa, pq, pc) / total, wc = 1.0 - wa - wb;
    const double expect = wa * lambert(a) + wb * lambert(b) + wc * lambert(c);
    EXPECT_NEAR(gouraud.at(px, py, 0), expect, 1e-6) << px << "," << py;
  }
}

} // namespace
} // namespace clr::test
