// Reference shadows: the hard shadow edge of a box over a floor from similar
// triangles, shadow methods and casts_shadows, a transparent caster's full
// shadow, planar shadows restricted to their plane, and area lights as the
// sum of their documented point samples.
#include "reference/reference_renderer.hpp"
#include "reference_test_util.hpp"
#include "scene/area_light_samples.hpp"

#include <gtest/gtest.h>

namespace clr::test {
namespace {

constexpr int kW = 160, kH = 120;
constexpr double kLightY = 4.0, kBoxTop = 1.0, kBoxHalf = 0.5;

// A box [-0.5, 0.5] x [0.2, 1] x [-0.5, 0.5] over a floor, a point light
// straight above it, seen from the top-down orthographic camera.
Scene box_scene(ShadowMethod method = ShadowMethod::map) {
  Scene s = basic_scene(kW, kH);
  top_down_ortho(s, 6.0);
  s.materials = {matte(glm::vec3(1.0f))};
  s.objects = {object_of(floor_quad(10.0f)), object_of(box({-0.5f, 0.2f, -0.5f}, {0.5f, 1.0f, 0.5f}))};
  Light l = point_light({0, kLightY, 0}, 16.0f);
  l.shadow.method = method;
  s.lights = {l};
  return s;
}

// World x of the shadow edge on the floor: the top face's edge seen from the light.
double shadow_edge_x() {
  return kBoxHalf * kLightY / (kLightY - kBoxTop);
}

bool floor_lit(const FloatImage& img, int x, int y) {
  return img.at(x, y, 0) > 0.05f;
}

// The pixel column whose centre is nearest world x (the view is 8 units wide).
int column_of(double world_x) {
  return static_cast<int>(std::floor((world_x / 4.0 + 1.0) * 0.5 * kW));
}

// A floor column inside the box's shadow ring (x in (0.5, 0.667)).
const int kInShadow = column_of(0.58);

TEST(ReferenceShadow, BoxShadowEdgeFromSimilarTriangles) {
  const Scene s = box_scene();
  const FloatImage img = ref::render_reference(s, {});
  const int row = kH / 2; // world z ~ 0: the edge runs along z here
  // Walk right from the box's side to the first lit floor pixel.
  int first_lit = -1;
  for (int x = kW / 2; x < kW; ++x) {
    const glm::dvec2 q = top_down_point(s, x, row);
    if (q.x <= kBoxHalf)
      continue; // the box's top face covers these pixels
    if (floor_lit(img, x, row)) {
      first_lit = x;
      break;
    }
  }
  ASSERT_GE(first_lit, 0);
  const double edge_px = (shadow_edge_x() / 4.0 + 1.0) * 0.5 * kW; // world x -> pixel x
  EXPECT_NEAR(first_lit, edge_px, 1.0);
  // Exactness: pixel centres strictly inside are dark, outside lit.
  for (int x = kW / 2; x < kW; ++x) {
    const double qx = top_down_point(s, x, row).x;
    if (qx > kBoxHalf + 1e-9 && qx < shadow_edge_x() - 1e-6) {
      EXPECT_FALSE(floor_lit(img, x, row)) << x;
    } else if (qx > shadow_edge_x() + 1e-6) {
      EXPECT_TRUE(floor_lit(img, x, row)) << x;
    }
  }
}

TEST(ReferenceShadow, MethodNoneAndNonCastersLeaveTheFloorLit) {
  const int x = kInShadow;
  Scene s = box_scene(ShadowMethod::none);
  EXPECT_TRUE(floor_lit(ref::render_reference(s, {}), x, kH / 2));
  s = box_scene(ShadowMethod::volume);
  EXPECT_FALSE(floor_lit(ref::render_reference(s, {}), x, kH / 2));
  s.objects[1].casts_shadows = false;
  EXPECT_TRUE(floor_lit(ref::render_reference(s, {}), x, kH / 2));
}

TEST(ReferenceShadow, TransparentCasterCastsAFullShadow) {
  Scene s = box_scene();
  s.materials.push_back(matte(glm::vec3(1.0f)));
  s.materials[1].alpha = 0.3f;
  auto glass = box({-0.5f, 0.2f, -0.5f}, {0.5f, 1.0f, 0.5f}, 1);
  s.objects[1] = object_of(glass);
  s.objects[1].transparent = true;
  s.objects[1].cull = Cull::none;
  s.objects[1].casts_shadows = true;
  s.render.transparency = Transparency::linked_list;
  const FloatImage img = ref::render_reference(s, {});
  const int x = kInShadow;
  EXPECT_EQ(img.at(x, kH / 2, 0), 0.0f);
}

// A small quad high up over a larger one at mid height over the floor.
TEST(ReferenceShadow, PlanarShadowsOnlyOnTheirPlaneWhenAsked) {
  Scene s = basic_scene(kW, kH);
  top_down_ortho(s, 6.0);
  s.materials = {matte(glm::vec3(1.0f))};
  s.objects = {object_of(floor_quad(10.0f)), object_of(floor_quad(1.5f, 1.0f)), object_of(floor_quad(0.3f, 2.0f))};
  Light l = point_light({0, kLightY, 0}, 16.0f);
  l.shadow.method = ShadowMethod::planar;
  l.shadow.plane = {0, 1, 0, 0};
  s.lights = {l};
  const int cy = kH / 2;
  const int floor_x = column_of(1.8); // floor, in the mid quad's shadow (x < 1.5 * 4 / 3)
  const int mid_x = column_of(0.8);   // mid quad, in the wider top quad's shadow (x < 0.6 * 3 / 2)
  ref::ReferenceOptions exact;
  const FloatImage all = ref::render_reference(s, exact);
  EXPECT_FALSE(floor_lit(all, floor_x, cy));
  EXPECT_TRUE(floor_lit(all, mid_x, cy)); // the small top quad's shadow ends at x = 0.45
  s.objects[2] = object_of(floor_quad(0.6f, 2.0f));
  const FloatImage all2 = ref::render_reference(s, exact);
  EXPECT_FALSE(floor_lit(all2, mid_x, cy));
  ref::ReferenceOptions planar;
  planar.planar_shadows_on_plane_only = true;
  const FloatImage on_plane = ref::render_reference(s, planar);
  EXPECT_TRUE(floor_lit(on_plane, mid_x, cy));    // the mid quad is off the plane: lit
  EXPECT_FALSE(floor_lit(on_plane, floor_x, cy)); // the floor still gets its shadow
}

TEST(ReferenceShadow, AreaLightSamplePattern) {
  Light l = point_light({1, 5, 2});
  l.direction = {0, -1, 0};
  l.area = AreaLight{{2.0, 1.0}, 4};
  const auto grid = area_light_sample_positions(l);
  ASSERT_EQ(grid.size(), 4u);
  // Pointing down: U = +x (width), V = +z (height); row by row along V.
  EXPECT_NEAR(grid[0].x, 0.5, 1e-12);
  EXPECT_NEAR(grid[0].z, 1.75, 1e-12);
  EXPECT_NEAR(grid[1].x, 1.5, 1e-12);
  EXPECT_NEAR(grid[3].z, 2.25, 1e-12);
  for (const auto& p : grid)
    EXPECT_NEAR(p.y, 5.0, 1e-12);
  const auto five = area_light_sample_positions(l, 5); // rows of 3 and 2
  ASSERT_EQ(five.size(), 5u);
  EXPECT_NEAR(five[0].x, 1.0 - 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(five[3].x, 0.5, 1e-12);
  EXPECT_NEAR(five[3].z, 2.25, 1e-12);
  EXPECT_EQ(area_light_sample_positions(l, 1).size(), 1u);
  Light sun = directional({0, -1, 0});
  sun.area = AreaLight{{1.0, 1.0}, 4};
  EXPECT_TRUE(area_light_sample_positions(sun).empty());
}

// An area light of N samples equals N point lights of I/N at those samples,
// each with its own shadow: soft shadows are the mean of hard ones.
TEST(ReferenceShadow, AreaLightIsTheMeanOfItsSamples) {
  Scene s = box_scene();
  Light area = s.lights[0];
  area.direction = {0, -1, 0};
  area.area = AreaLight{{1.5, 1.0}, 6};
  s.lights = {area};
  const FloatImage soft = ref::render_reference(s, {});
  Scene points = s;
  points.lights.clear();
  for (const glm::dvec3& p : area_light_sample_positions(area)) {
    Light l = area;
    l.area.reset();
    l.position = p;
    l.intensity = area.intensity / 6.0f;
    points.lights.push_back(l);
  }
  const FloatImage hard_sum = ref::render_reference(points, {});
  for (std::size_t i = 0; i < soft.pixels.size(); ++i)
    ASSERT_NEAR(soft.pixels[i], hard_sum.pixels[i], 1e-5) << i;
  // There is a penumbra: the shadow AOV (mean visibility over the samples)
  // takes values strictly between 0 and 1 on the floor.
  ref::ReferenceOptions shadow_aov;
  shadow_aov.aov = ref::Aov::shadow;
  const FloatImage vis = ref::render_reference(s, shadow_aov);
  bool penumbra = false;
  for (int x = column_of(0.51); x < kW && !penumbra; ++x)
    penumbra = vis.at(x, kH / 2, 0) > 0.1f && vis.at(x, kH / 2, 0) < 0.9f;
  EXPECT_TRUE(penumbra);
}

TEST(ReferenceShadow, ShadowAovIsTheFirstShadowedLightsVisibility) {
  Scene s = box_scene();
  Light unshadowed = directional({0, -1, 0});
  s.lights.insert(s.lights.begin(), unshadowed);
  ref::ReferenceOptions opts;
  opts.aov = ref::Aov::shadow;
  const FloatImage img = ref::render_reference(s, opts);
  const int x = kInShadow;
  EXPECT_EQ(img.at(x, kH / 2, 0), 0.0f);      // in the box's shadow
  EXPECT_EQ(img.at(kW - 2, kH / 2, 0), 1.0f); // lit floor
}

} // namespace
} // namespace clr::test
