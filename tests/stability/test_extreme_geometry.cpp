// Extreme geometry: vertices 1e6 units from the eye (crossing the near plane),
// triangles thousands of times the screen, a million sub-pixel triangles,
// scenes 1e5..1e6 units from the origin, near/far ratios up to 1e10.
#include "stability_support.hpp"
#include "support/scene_builder.hpp"

#include <gtest/gtest.h>

namespace clr::test {
namespace {

// The ray-cast reference of `s`, with a sample marked ambiguous also where the
// answer changes when any object moves by +-delta along x, y or z: float
// vertex positions and the float vertex transform place a vertex at |p| to
// about |p| * 2^-24 (a few ulp after the transform), so a scene with
// coordinates of 1e6 is only defined to ~0.1 units near the eye.
RayReference stable_reference(const Scene& s, double delta) {
  RayReference ref = ray_reference(s);
  if (delta <= 0)
    return ref;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      Scene moved = s;
      glm::dvec3 t(0.0);
      t[axis] = sign * delta;
      for (Object& o : moved.objects)
        o.model = glm::translate(glm::dmat4(1.0), t) * o.model;
      RayReference r = ray_reference(moved);
      for (std::size_t i = 0; i < ref.counts.size(); ++i)
        if (r.counts[i].ambiguous || r.counts[i].front != ref.counts[i].front || r.counts[i].back != ref.counts[i].back)
          ref.counts[i].ambiguous = true;
    }
  return ref;
}

double float_position_delta(double kMaxCoordinate) {
  return 4.0 * kMaxCoordinate / 16777216.0;
}

// Coverage equals the stable reference wherever that is unambiguous; returns
// the number of samples compared.
int expect_coverage_matches(const SceneCoverage& c, const RayReference& ref, const std::string& what) {
  int compared = 0, bad = 0;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      const RayCount& r = ref.at(x, y);
      if (r.ambiguous)
        continue;
      ++compared;
      if (c.at(x, y) != std::uint32_t(r.front + r.back) && ++bad <= 5)
        ADD_FAILURE() << what << ": sample " << x << "," << y << " covered " << c.at(x, y) << " times, exact "
                      << r.front + r.back;
    }
  return compared;
}

// A material lit by one directional light straight down and an ambient light:
// the floor's exact colour is ka * Ia + kd * I (n = l = +y), the same at every
// floor sample, whatever the distance.
constexpr float kKa = 0.25f, kKd = 0.5f, kIa = 0.2f, kI = 0.8f;
int floor_material(Scene& s) {
  Material m;
  m.ka = glm::vec3(kKa);
  m.kd = glm::vec3(kKd);
  return add_material(s, m);
}
void floor_lights(Scene& s) {
  s.lights.push_back(ambient_light(kIa));
  s.lights.push_back(directional_light({0, -1, 0}, kI));
}

// The floor y = 0 reaching 1e6 units in front of and behind the eye: its two
// triangles cross the near plane, with vertices 1e6 behind the eye. Every
// sample whose ray meets the floor is covered exactly once (matching the ray
// cast, up to the float placement of 1e6-unit vertices), the sky never; the
// colour is the exact constant on every floor pixel (1e-5: float shading
// arithmetic on interpolated, renormalised constant normals).
TEST(ExtremeGeometry, FloorReachingFarBehindTheEye) {
  for (double extent : {1e3, 1e5, 1e6})
    for (bool rotated : {false, true}) {
      Scene s = empty_scene(96, 64);
      s.image.background = glm::vec3(0.0f);
      s.camera.eye = {0, 1.5, 0};
      s.camera.target = rotated ? glm::dvec3(0.7, 0.9, -1) : glm::dvec3(0, 1.2, -1);
      s.camera.near = 0.1;
      s.camera.far = 1e8;
      int mat = floor_material(s);
      add_object(s, make_plane(2 * extent, 2 * extent), mat);
      floor_lights(s);
      std::string what = "extent " + std::to_string(extent) + (rotated ? " rotated" : "");
      SceneCoverage c = scene_coverage(s);
      EXPECT_EQ(c.counters.clipped, 2u) << what;
      RayReference ref = stable_reference(s, float_position_delta(extent));
      int compared = expect_coverage_matches(c, ref, what);
      EXPECT_GT(compared, c.width * c.height * 9 / 10) << what;
      RenderResult img = render_float(s);
      ASSERT_EQ(count_non_finite(img.rgb), 0u) << what;
      float want = kKa * kIa + kKd * kI, worst = 0;
      int floor_pixels = 0;
      for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
          const RayCount& r = ref.at(x, y);
          if (r.ambiguous)
            continue;
          for (int k = 0; k < 3; ++k) {
            float v = img.rgb[3 * (std::size_t(y) * img.width + x) + k];
            worst = std::max(worst, std::abs(v - (r.front ? want : 0.0f)));
          }
          floor_pixels += r.front;
        }
      EXPECT_GT(floor_pixels, 1000) << what;
      EXPECT_LT(worst, 1e-5f) << what;
    }
}

// A wall passing 0.02 units beside the eye, its triangle reaching `extent`
// in front and behind: the near plane cuts it in view, so the cut edge is on
// screen. Its position is exact to what float vertex positions allow
// (stable_reference): near the eye (w = near = 0.1) a placement error of
// |p| * 2^-24 units moves the cut edge by |p| * 2^-24 / 0.1 * 88 samples: 0.05
// at 1e2, 0.5 at 1e4, ~5 samples at 1e6 (measured: 1 column at 1e4, 5 at 1e6).
// Up to 1e3 that leaves 90% of the samples exactly determined.
TEST(ExtremeGeometry, WallCrossingTheNearPlaneBesideTheEye) {
  for (double extent : {1e2, 1e3, 1e4, 1e5, 1e6}) {
    Mesh m;
    m.source = "test:wall";
    auto p = [](double y, double z) { return glm::vec3(float(0.02 + 0.5 * z), float(y), float(z)); };
    m.positions = {p(-extent, -extent), p(extent, -extent), p(0, extent)};
    m.normals.assign(3, glm::vec3(0.0f));
    m.triangles = {{0, 1, 2}};
    m.tri_material = {0};
    Scene s = empty_scene(96, 64);
    s.camera.eye = {0, 0, 0};
    s.camera.target = {-0.3, 0, -1};
    s.camera.near = 0.1;
    s.camera.far = 1e8;
    add_object(s, m, 0);
    s.objects[0].cull = Cull::none;
    std::string what = "extent " + std::to_string(extent);
    SceneCoverage c = scene_coverage(s);
    EXPECT_EQ(c.counters.clipped, 1u) << what;
    for (std::uint32_t n : c.counts)
      ASSERT_LE(n, 1u) << what;
    RayReference ref = stable_reference(s, float_position_delta(extent));
    int compared = expect_coverage_matches(c, ref, what);
    if (extent <= 1e3) {
      EXPECT_GT(compared, c.width * c.height * 9 / 10) << what;
    }
    s.lights.push_back(point_light({0.5, 0.5, 0.0}, 1.0f));
    EXPECT_EQ(count_non_finite(render_float(s).rgb), 0u) << what;
  }
}

// One triangle 1e4 .. 1e7 units across at distance 1 (thousands to millions
// of screen sizes): guard-band clipping keeps every sample covered exactly
// once and the colour exact.
TEST(ExtremeGeometry, TriangleThousandsOfTimesTheScreen) {
  for (double size : {1e4, 1e5, 1e7}) {
    Scene s = empty_scene(64, 48);
    s.camera.eye = {0, 0, 1};
    s.camera.target = {0, 0, 0};
    s.camera.near = 0.5;
    s.camera.far = 10;
    Mesh m;
    m.source = "test:huge";
    m.positions = {glm::vec3(-size, -size, 0), glm::vec3(size, -size, 0), glm::vec3(0, size, 0)};
    m.normals.assign(3, glm::vec3(0, 0, 1));
    m.triangles = {{0, 1, 2}};
    m.tri_material = {0};
    Material mat;
    mat.ka = glm::vec3(kKa);
    mat.kd = glm::vec3(kKd);
    add_object(s, m, add_material(s, mat));
    s.lights.push_back(ambient_light(kIa));
    s.lights.push_back(directional_light({0, 0, -1}, kI));
    SceneCoverage c = scene_coverage(s);
    EXPECT_EQ(c.counters.clipped, 1u);
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x)
        ASSERT_EQ(c.at(x, y), 1u) << "size " << size << " sample " << x << "," << y;
    RenderResult img = render_float(s);
    float want = kKa * kIa + kKd * kI;
    for (float v : img.rgb)
      ASSERT_NEAR(v, want, 1e-5f) << "size " << size;
  }
}

// ~1e6 triangles, each ~0.01 sample^2, filling a 64 x 64 view: every sample
// covered exactly once (no crack, no double coverage), counters consistent,
// the image finite and exact.
Mesh grid_plane(int n, double size) {
  // n x n quads in the z = 0 plane, [-size/2, size/2]^2, facing +z.
  Mesh m;
  m.source = "test:grid";
  m.positions.reserve(std::size_t(n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.positions.emplace_back(float(size * (double(i) / n - 0.5)), float(size * (double(j) / n - 0.5)), 0.0f);
  m.normals.assign(m.positions.size(), glm::vec3(0, 0, 1));
  m.triangles.reserve(std::size_t(2) * n * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      std::uint32_t a = std::uint32_t(j * (n + 1) + i), b = a + 1, c = a + std::uint32_t(n) + 2,
                    d = a + std::uint32_t(n) + 1;
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  m.tri_material.assign(m.triangles.size(), 0);
  return m;
}

TEST(ExtremeGeometry, MillionSubPixelTriangles) {
  const int n = 708; // 2 * 708^2 = 1,002,528 triangles
  for (bool ortho : {true, false}) {
    Scene s = empty_scene(64, 64);
    s.camera.eye = {0, 0, 10};
    s.camera.target = {0, 0, 0};
    s.camera.near = 1;
    s.camera.far = 100;
    double size;
    if (ortho) {
      s.camera.projection = Projection::orthographic;
      s.camera.ortho_height = 8;
      size = 8.0; // exactly the view
    } else {
      size = 12.0; // beyond the view on every side
    }
    Material mat;
    mat.ka = glm::vec3(kKa);
    mat.kd = glm::vec3(kKd);
    add_object(s, grid_plane(n, size), add_material(s, mat),
               glm::rotate(glm::dmat4(1.0), ortho ? 0.0 : 0.3, glm::dvec3(1, 0, 0)));
    s.lights.push_back(ambient_light(kIa));
    const std::uint32_t tris = 2u * n * n;
    std::string what = ortho ? "ortho" : "perspective";
    SceneCoverage c = scene_coverage(s);
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x)
        ASSERT_EQ(c.at(x, y), 1u) << what << " sample " << x << "," << y;
    EXPECT_EQ(c.counters.fragments, 64u * 64u) << what;
    // A triangle this small covers at most one sample: every covered sample's
    // triangle was emitted, and nothing was lost on the way.
    EXPECT_GE(c.counters.raster_tris, 64u * 64u) << what;
    EXPECT_LE(c.counters.raster_tris + c.counters.outside + c.counters.culled, tris) << what;
    EXPECT_GE(c.counters.bin_entries, c.counters.raster_tris) << what;
    RenderStats st;
    RenderResult img = render_float(s, "", &st);
    ASSERT_EQ(count_non_finite(img.rgb), 0u) << what;
    for (float v : img.rgb)
      ASSERT_NEAR(v, kKa * kIa, 1e-6f) << what;
    EXPECT_EQ(st.counters.triangles_in, tris) << what;
    EXPECT_EQ(st.counters.fragments, 64u * 64u) << what;
    EXPECT_EQ(st.counters.raster_triangles, c.counters.raster_tris) << what;
    EXPECT_EQ(st.counters.bin_entries, c.counters.bin_entries) << what;
  }
}

// A million-triangle sphere (cull back / none) on a 64 x 64 view: T == 2F at
// every sample, F <= 1, F == 1 well inside the silhouette, 0 well outside.
TEST(ExtremeGeometry, MillionTriangleSphere) {
  Scene s = empty_scene(64, 64);
  s.camera.eye = {0, 0, 3};
  s.camera.fov_y_deg = 60;
  add_object(s, make_sphere(1.0, 1000, 500), 0, glm::rotate(glm::dmat4(1.0), 0.7, glm::dvec3(1, 0.2, 0)));
  ASSERT_GT(s.objects[0].mesh->triangles.size(), 990000u);
  Scene none = s;
  none.objects[0].cull = Cull::none;
  SceneCoverage f = scene_coverage(s), t = scene_coverage(none);
  // Silhouette: a disc of angular radius asin(1/3) around the view axis.
  double r_px = std::tan(std::asin(1.0 / 3.0)) / std::tan(glm::radians(30.0)) * 32.0;
  int inside = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      ASSERT_EQ(t.at(x, y), 2 * f.at(x, y)) << x << "," << y;
      ASSERT_LE(f.at(x, y), 1u) << x << "," << y;
      double r = std::hypot(x + 0.5 - 32, y + 0.5 - 32);
      if (r < r_px - 0.5) {
        ASSERT_EQ(f.at(x, y), 1u) << x << "," << y;
        ++inside;
      }
      if (r > r_px + 0.5) {
        ASSERT_EQ(f.at(x, y), 0u) << x << "," << y;
      }
    }
  EXPECT_GT(inside, 1000);
  s.lights.push_back(point_light({1, 2, 3}, 10.0f));
  EXPECT_EQ(count_non_finite(render_float(s).rgb), 0u);
}

// The same scene translated by 1e5 and 1e6 (and a non-dyadic offset), camera
// and lights following: the rasterizer composes model-view matrices in double
// and the kernels see camera-relative coordinates, so the image equals the
// untranslated one. Tolerance: 1e-5 per channel. The only difference allowed
// is the float rounding of the composed matrices (view * model computed from
// 1e6-sized terms in double: error ~1e-10, so a matrix entry may round to the
// neighbouring float): a 1-ulp change of view-space vertices (~6e-8
// relative), far below 1/256 sample and below 1e-5 in colour; a snapped
// vertex may still move by one subpixel, so at most 0.5% of the pixels (those
// on silhouettes) may differ more. (Float object positions at 1e6 would be
// off by 0.06 units: thousands of pixels would differ.)
Scene lit_scene(glm::dvec3 offset) {
  Scene s = empty_scene(96, 72);
  s.camera.eye = offset + glm::dvec3(0.7, 1.8, 4.2);
  s.camera.target = offset + glm::dvec3(0, 0.6, 0);
  Material ball;
  ball.kd = glm::vec3(0.7f, 0.3f, 0.2f);
  ball.ka = glm::vec3(0.2f);
  ball.ks = glm::vec3(0.6f);
  ball.ns = 60;
  Material floor;
  floor.kd = glm::vec3(0.4f, 0.5f, 0.6f);
  floor.ks = glm::vec3(0.2f);
  floor.ns = 8;
  glm::dmat4 at = glm::translate(glm::dmat4(1.0), offset);
  add_object(s, make_sphere(0.8, 48, 24), add_material(s, ball), glm::translate(at, {0, 0.8, 0}));
  add_object(s, make_torus(0.6, 0.2, 32, 12), add_material(s, ball),
             glm::rotate(glm::translate(at, {1.4, 0.4, -0.5}), 1.1, glm::dvec3(1, 0, 0.3)), Shading::gouraud);
  add_object(s, make_plane(6, 6), add_material(s, floor), at, Shading::flat);
  s.lights.push_back(ambient_light(0.1f));
  s.lights.push_back(point_light(offset + glm::dvec3(2, 3, 2), 12.0f));
  Light spot;
  spot.type = LightType::spot;
  spot.position = offset + glm::dvec3(-1.5, 3, 1);
  spot.direction = glm::normalize(glm::dvec3(0.4, -1, -0.3));
  spot.cutoff_deg = 35;
  spot.exponent = 4;
  spot.intensity = 9;
  s.lights.push_back(spot);
  s.lights.push_back(directional_light({-1, -2, -0.5}, 0.5f));
  return s;
}

TEST(ExtremeGeometry, TranslatedSceneWithCameraFollowingGivesTheSameImage) {
  RenderResult base = render_float(lit_scene(glm::dvec3(0.0)));
  for (glm::dvec3 offset : {glm::dvec3(1e5, 0, 0), glm::dvec3(0, -1e5, 1e5), glm::dvec3(1e6, 1e6, 1e6),
                            glm::dvec3(1e6 + 0.3712, -1e6 / 3.0, 0.7e6 + 0.0913)}) {
    RenderResult img = render_float(lit_scene(offset));
    ASSERT_EQ(count_non_finite(img.rgb), 0u);
    std::size_t over = 0, pixels = std::size_t(img.width) * img.height;
    float worst = 0;
    for (std::size_t p = 0; p < pixels; ++p) {
      float d = 0;
      for (int k = 0; k < 3; ++k)
        d = std::max(d, std::abs(img.rgb[3 * p + k] - base.rgb[3 * p + k]));
      over += d > 1e-5f;
      worst = std::max(worst, d);
    }
    RecordProperty("max_difference", std::to_string(worst));
    EXPECT_LE(over, pixels / 200) << "offset " << offset.x << "," << offset.y << "," << offset.z << ": worst " << worst;
  }
}

// Two surfaces 1e-3 (and 1e-5) apart relative in depth, at distances across
// near/far ranges of ratio 1e4 .. 1e10, stay ordered: the nearer one is seen
// at every pixel (triangle-id AOV). The farther surface is the first object,
// so it owns the lower triangle ids and would win any depth tie. The farther
// surface is the nearer one scaled about the eye by (1 + rel), so it lies
// behind it along every ray, by exactly that factor; both are tilted so the
// depth varies across them (1/d interpolated across the triangles).
TEST(ExtremeGeometry, DepthOrderAcrossNearFarRatios) {
  struct Range {
    double near, far;
  };
  for (Range r : {Range{1e-4, 1}, Range{1e-3, 1e3}, Range{0.01, 1e4}, Range{0.1, 1e5}, Range{1, 1e6}, Range{1e-4, 1e6}})
    for (double rel : {1e-3, 1e-5})
      for (double where : {0.0, 0.5, 1.0}) {
        // Distance between 2 near and far / 2 (geometric interpolation).
        double d = std::exp(std::log(2 * r.near) + where * (std::log(r.far / 2.0 / (1 + rel)) - std::log(2 * r.near)));
        Scene s = empty_scene(48, 32);
        s.camera.eye = {0, 0, 0};
        s.camera.target = {0, 0, -1};
        s.camera.near = r.near;
        s.camera.far = r.far;
        // A quad filling the view at distance d, tilted by 40 degrees about y.
        glm::dmat4 near_quad = glm::translate(glm::dmat4(1.0), {0, 0, -d}) *
                               glm::rotate(glm::dmat4(1.0), glm::radians(40.0), glm::dvec3(0, 1, 0)) *
                               glm::rotate(glm::dmat4(1.0), glm::radians(90.0), glm::dvec3(1, 0, 0));
        Mesh quad = make_plane(1.2 * d, 1.2 * d);
        glm::dmat4 far_quad = glm::scale(glm::dmat4(1.0), glm::dvec3(1 + rel)) * near_quad;
        add_object(s, quad, 0, far_quad);
        add_object(s, quad, 0, near_quad);
        RenderResult ids = render_float(s, "triangle-id");
        std::string what = "near " + std::to_string(r.near) + " far " + std::to_string(r.far) + " d " +
                           std::to_string(d) + " rel " + std::to_string(rel);
        int wrong = 0, seen = 0;
        for (int y = 0; y < ids.height; ++y)
          for (int x = 0; x < ids.width; ++x) {
            long id = decode_triangle_id(ids, x, y);
            seen += id >= 0;
            wrong += id == 0 || id == 1;
          }
        EXPECT_EQ(wrong, 0) << what;
        EXPECT_GT(seen, ids.width * ids.height / 2) << what;
      }
}

} // namespace
} // namespace clr::test
