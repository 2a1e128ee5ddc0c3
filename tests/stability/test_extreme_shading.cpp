// Extreme shading: shininess 0 .. 1e6 (0^0 = 1), a light on the surface
// (distance 0), a light exactly in the tangent plane, a spot exactly at its
// cutoff, HDR values far above 1 through EXR, alpha exactly 0 and 1.
#include "image/image_write.hpp"
#include "reference/reference_renderer.hpp"
#include "stability_support.hpp"
#include "support/reference_compare.hpp"
#include "support/scene_builder.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

namespace clr::test {
namespace {

// Gouraud colours come from colour/w and 1/w planes evaluated far from their
// reference point for clipped triangles: float rounding of ~1e-5 relative
// (see GouraudConstantColourIsInterpolatedExactly). Phong and flat are exact
// to float rounding of the final sum.
float shading_tolerance(Shading shading, float value) {
  return shading == Shading::gouraud ? 2e-5f * value : 1e-6f;
}

const char* shading_name(Shading s) {
  return s == Shading::flat ? "flat" : s == Shading::gouraud ? "gouraud" : "phong";
}

glm::vec3 pixel(const RenderResult& r, int x, int y) {
  const float* p = &r.rgb[3 * (std::size_t(y) * r.width + x)];
  return {p[0], p[1], p[2]};
}

// A floor seen at a grazing angle, lit by a directional light from behind the
// camera, also grazing (n.l = 0.0995 > 0): the mirror direction r points away
// from the viewer, so v.r < 0 and the Phong base max(0, v.r) is 0 at every
// floor sample. With ns = 0 the contract's 0^0 = 1 gives spec = 1 wherever
// n.l > 0: the specular AOV is ks * I exactly; with ns = 1 it is 0. A second
// light from below (n.l = -1) adds nothing, whatever ns.
Scene grazing_floor(float ns, Shading shading, Reflection reflection) {
  Scene s = empty_scene(64, 48);
  s.camera.eye = {0, 0.5, 6};
  s.camera.target = {0, 0.3, 0};
  s.render.reflection = reflection;
  Material m;
  m.ka = glm::vec3(0.0f);
  m.kd = glm::vec3(0.0f);
  m.ks = glm::vec3(1.0f);
  m.ns = ns;
  add_object(s, make_plane(40, 40), add_material(s, m), glm::dmat4(1.0), shading);
  s.lights.push_back(directional_light({0, -0.1, -1}, 0.7f));
  s.lights.push_back(directional_light({0, 1, 0}, 0.3f));
  return s;
}

TEST(ExtremeShading, ShininessZeroMeansSpecularOneWhereLit) {
  for (Shading shading : {Shading::phong, Shading::gouraud, Shading::flat})
    for (Reflection refl : {Reflection::phong, Reflection::blinn_phong}) {
      std::string what = std::string(shading_name(shading)) + " reflection " + std::to_string(int(refl));
      RenderResult zero = render_float(grazing_floor(0.0f, shading, refl), "specular");
      RenderResult ids = render_float(grazing_floor(0.0f, shading, refl), "triangle-id");
      int floor = 0;
      for (int y = 0; y < zero.height; ++y)
        for (int x = 0; x < zero.width; ++x) {
          if (decode_triangle_id(ids, x, y) < 0)
            continue;
          ++floor;
          ASSERT_NEAR(pixel(zero, x, y).g, 0.7f, shading_tolerance(shading, 0.7f)) << what << " at " << x << "," << y;
        }
      EXPECT_GT(floor, 500) << what;
      // Phong shading: v.r < 0 at every floor sample, 0^1 = 0. (Gouraud and flat
      // evaluate at vertices / centroids behind the camera, where v.r > 0.)
      if (refl == Reflection::phong && shading == Shading::phong) {
        RenderResult one = render_float(grazing_floor(1.0f, shading, refl), "specular");
        for (float v : one.rgb)
          ASSERT_EQ(v, 0.0f) << what;
      }
    }
}

// A Phong-lit sphere with ns = 1, 1e4, 1e6: finite, within [0, ks I att], and
// equal to the double-precision reference where the specular term is not
// ill-conditioned. The term (v.r)^ns has relative sensitivity ns * d(v.r),
// and float shading on interpolated normals gives d(v.r) ~ 1e-6 (a tessellated
// sphere's renormalised normal vs the reference's exact hit normal agree to
// ~1e-7 per component), so the tolerance is 2e-4 + 2e-6 * ns * ref.
TEST(ExtremeShading, HugeShininessStaysFiniteAndMatchesTheReference) {
  for (float ns : {1.0f, 1e4f, 1e6f}) {
    Scene s = empty_scene(96, 72);
    Material m;
    m.ka = glm::vec3(0.0f);
    m.kd = glm::vec3(0.0f);
    m.ks = glm::vec3(1.0f);
    m.ns = ns;
    add_object(s, make_sphere(1.0, 192, 96), add_material(s, m));
    s.lights.push_back(point_light(s.camera.eye + glm::dvec3(0.01, 0.02, 0), 25.0f)); // highlight near the centre
    RenderResult img = render_float(s, "specular");
    ASSERT_EQ(count_non_finite(img.rgb), 0u) << ns;
    ref::ReferenceOptions ro;
    ro.aov = ref::Aov::specular;
    FloatImage want = ref::render_reference(s, ro);
    std::vector<int> obj = reference_objects(s);
    float peak = 0, worst_excess = 0;
    for (int y = 1; y + 1 < img.height; ++y)
      for (int x = 1; x + 1 < img.width; ++x) {
        float v = pixel(img, x, y).r;
        ASSERT_GE(v, 0.0f);
        ASSERT_LE(v, 25.0f / 16.0f) << "above ks * I * att at the nearest point";
        peak = std::max(peak, v);
        bool interior = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            interior &= obj[std::size_t(y + dy) * img.width + x + dx] == 0;
        if (!interior)
          continue;
        float r = want.at(x, y, 0);
        worst_excess = std::max(worst_excess, std::abs(v - r) - (2e-4f + 2e-6f * ns * r));
      }
    EXPECT_LE(worst_excess, 0.0f) << "ns " << ns;
    if (ns == 1.0f) {
      EXPECT_GT(peak, 1.0f) << "ns " << ns; // the highlight is there
    }
  }
}

// Orthographic view straight down at the floor y = 0, 1 world unit = 1 pixel:
// pixel (32, 32)'s centre is the world point (0.5, 0, 0.5) exactly.
Scene floor_from_above(float ks) {
  Scene s = empty_scene(64, 64);
  s.camera.eye = {0, 5, 0};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, -1};
  s.camera.projection = Projection::orthographic;
  s.camera.ortho_height = 64;
  s.camera.near = 1;
  s.camera.far = 10;
  Material m;
  m.ka = glm::vec3(0.5f);
  m.kd = glm::vec3(0.8f);
  m.ks = glm::vec3(ks);
  m.ns = 10;
  add_object(s, make_plane(64, 64), add_material(s, m));
  s.lights.push_back(ambient_light(0.1f));
  return s;
}

// A point light on the surface, at a pixel centre: distance 0 there. The
// renderer clamps the distance to 1e-6 and takes l = n, so the colour is
// finite (huge with inverse-square attenuation, kd * I with constant
// attenuation); every other floor point has the light in its tangent plane
// (n.l = 0 up to the float rounding of the interpolated depth, ~1e-7), so
// it gets only ambient light.
TEST(ExtremeShading, LightOnTheSurfaceIsFinite) {
  for (glm::dvec3 att : {glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0)}) {
    Scene s = floor_from_above(0.5f);
    Light l = point_light({0.5, 0, 0.5}, 2.0f);
    l.attenuation = att;
    s.lights.push_back(l);
    // Not Gouraud: see GouraudUnderAnOrthographicCamera (known bug).
    for (Shading shading : {Shading::phong, Shading::flat}) {
      s.objects[0].shading = shading;
      RenderResult img = render_float(s);
      ASSERT_EQ(count_non_finite(img.rgb), 0u) << shading_name(shading);
      for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
          glm::vec3 c = pixel(img, x, y);
          if (shading == Shading::phong && x == 32 && y == 32) {
            if (att.x == 1) // constant attenuation: kd * I * (n.l = 1) + ks * I * (v.r = 1)^ns + ka * Ia
              EXPECT_NEAR(c.r, 0.8f * 2.0f + 0.5f * 2.0f + 0.05f, 1e-5f);
            else
              EXPECT_GT(c.r, 1e6f); // I / (1e-6)^2-ish, finite
            continue;
          }
          // Elsewhere only ambient (flat evaluates at the centroids, which
          // are not at the light).
          ASSERT_NEAR(c.r, 0.05f, 1e-5f) << shading_name(shading) << " at " << x << "," << y;
        }
    }
  }
}

// A directional light travelling exactly in the floor's tangent plane
// (direction (1, 0, 0)), camera rotated about x only so the light's view-space
// direction and the floor's view-space normal stay exactly perpendicular in
// float: n.l = 0, so no light (spec = 0 where n.l <= 0): the colour is
// ka * Ia. A point light at height 0 is in the tangent plane too, up to the
// float rounding of the interpolated position (n.l ~ 1e-7).
Scene tangent_light_scene(Shading shading) {
  Scene s = empty_scene(64, 48);
  s.camera.eye = {0, 3, 5};
  s.camera.target = {0, 0, 0};
  Material m;
  m.ka = glm::vec3(0.5f);
  m.kd = glm::vec3(0.8f);
  m.ks = glm::vec3(0.7f);
  m.ns = 2;
  add_object(s, make_plane(20, 20), add_material(s, m), glm::dmat4(1.0), shading);
  s.lights.push_back(ambient_light(0.1f));
  s.lights.push_back(directional_light({1, 0, 0}, 3.0f));
  return s;
}

// Largest |colour - ka * Ia| over the floor.
float tangent_light_error(const Scene& s) {
  RenderResult img = render_float(s), ids = render_float(s, "triangle-id");
  float worst = 0;
  int floor = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (decode_triangle_id(ids, x, y) >= 0) {
        ++floor;
        worst = std::max(worst, std::abs(pixel(img, x, y).r - 0.05f));
      }
  EXPECT_GT(floor, 1000);
  return worst;
}

TEST(ExtremeShading, LightInTheTangentPlaneGivesNoLight) {
  for (Shading shading : {Shading::phong, Shading::gouraud})
    EXPECT_LE(tangent_light_error(tangent_light_scene(shading)), shading_tolerance(shading, 0.05f))
        << shading_name(shading);
  Scene p = tangent_light_scene(Shading::phong);
  p.lights.back() = point_light({-3, 0, 1}, 3.0f);
  p.materials.back().ks = glm::vec3(0.0f); // diffuse only: n.l ~ 1e-7 gives ~1e-7
  EXPECT_LE(tangent_light_error(p), 1e-5f);
}

// Found by this suite (fixed in 0c46040: face normals from object space through
// the normal matrix): flat shading computed the face normal as a float cross
// product of view-space positions, which FMA contraction makes inexact
// (a*b - b*a != 0), so for a light exactly in the tangent plane n.l was +-1e-8
// instead of 0. Where it is positive the Phong term does not vanish (as
// n.l -> 0+, r -> -l and spec -> (v.(-l))^ns): the floor showed a full
// highlight (1.02 here) instead of no light.
TEST(ExtremeShading, LightInTheTangentPlaneGivesNoLightFlat) {
  EXPECT_LE(tangent_light_error(tangent_light_scene(Shading::flat)), 1e-6f);
}

// A spot light at height 1 pointing along +x with cutoff 90 degrees sits above
// the world line x = 0.5, which is exactly the centre of pixel column 32: the
// points of that column are exactly at the cutoff (cos phi = 0 = cos 90),
// which the contract's "outside the cone nothing" keeps inside (phi <= cutoff),
// with factor (cos phi)^0 = 1; columns x <= 31 are outside. The lit value at
// column 32 is kd * I / s^3 with s the distance to the light (n.l = 1/s).
TEST(ExtremeShading, SpotExactlyAtTheCutoff) {
  Scene s = floor_from_above(0.0f);
  Light l;
  l.type = LightType::spot;
  l.position = {0.5, 1, 0};
  l.direction = {1, 0, 0};
  l.cutoff_deg = 90;
  l.exponent = 0;
  l.intensity = 2;
  s.lights.push_back(l);
  RenderResult img = render_float(s);
  ASSERT_EQ(count_non_finite(img.rgb), 0u);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 32; ++x)
      ASSERT_NEAR(pixel(img, x, y).r, 0.05f, 1e-6f) << "outside the cone at " << x << "," << y;
    double z = (y + 0.5) - 32.0; // world z of the row (view y axis = -z)
    double dist = std::sqrt(1.0 + z * z);
    float want = float(0.05 + 0.8 * 2.0 / (dist * dist * dist));
    ASSERT_NEAR(pixel(img, 32, y).r, want, 2e-6f * want) << "on the cutoff at row " << y;
  }
  // A narrower cone with exponent: the factor at the boundary is (cos 60)^4,
  // never more, never NaN; the lit area is the analytic ellipse on the floor
  // within one pixel.
  s.lights.back().cutoff_deg = 60;
  s.lights.back().exponent = 4;
  s.lights.back().direction = glm::normalize(glm::dvec3(0, -1, 0));
  RenderResult narrow = render_float(s);
  ASSERT_EQ(count_non_finite(narrow.rgb), 0u);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      double wx = x + 0.5 - 32 - 0.5, wz = (y + 0.5) - 32 - 0.0; // relative to the light's foot (0.5, 0, 0)
      double r = std::hypot(wx, wz), cone = std::tan(glm::radians(60.0));
      float v = pixel(narrow, x, y).r;
      if (r > cone + 0.75) {
        ASSERT_NEAR(v, 0.05f, 1e-6f) << x << "," << y;
      }
      if (r < cone - 0.75) {
        ASSERT_GT(v, 0.05f) << x << "," << y;
      }
    }
}

// Colours far above 1 reach a float output unclamped: background [5, 10, 100]
// and an emissive + strongly lit quad, rendered to .exr by the CLI and read
// back, equal the float render; the PNG of the same scene saturates at 255.
// 1 sample per pixel (output_float_row) and 16 (output_float's box filter):
// both output paths keep values far above 1.
TEST(ExtremeShading, HdrValuesSurviveInExr) {
  for (int samples : {1, 16}) {
    SCOPED_TRACE("samples " + std::to_string(samples));
    auto dir = stability_scratch();
    write_text(dir / "hdr.json", R"({
  "format": "clraster-scene/1",
  "image": { "width": 48, "height": 32, "background": [5, 10, 100] },
  "camera": { "eye": [0, 0, 3], "target": [0, 0, 0], "fov_y": 40 },
  "materials": { "hot": { "kd": 1, "ka": 1, "ke": [1, 0.5, 0] } },
  "lights": [ { "type": "ambient", "color": [200, 300, 400] },
              { "type": "directional", "direction": [0, 0, -1], "intensity": 1000 } ],
  "objects": [ { "primitive": "plane", "size": [1, 1], "material": "hot", "shading": "flat",
                 "transform": { "rotate": [1, 0, 0, 90] } } ],
  "render": { "transparency": { "method": "none" }, "samples": )" +
                                     std::to_string(samples) + R"( }
})");
    std::string exe = "\"" + clraster_binary().string() + "\" render \"" + (dir / "hdr.json").string() + "\" -o ";
    ASSERT_EQ(run_command(exe + "\"" + (dir / "hdr.exr").string() + "\" > /dev/null"), 0);
    ASSERT_EQ(run_command(exe + "\"" + (dir / "hdr.png").string() + "\" > /dev/null"), 0);
    FloatImage exr = read_image(dir / "hdr.exr"), png = read_image(dir / "hdr.png");
    RenderResult direct = render_float(load_scene_file(dir / "hdr.json"));
    EXPECT_EQ(exr.pixels, direct.rgb);
    // Background corner and the quad's centre: ke + ka * Ia + kd * I (n.l = 1).
    EXPECT_EQ(exr.at(0, 0, 0), 5.0f);
    EXPECT_EQ(exr.at(0, 0, 1), 10.0f);
    EXPECT_EQ(exr.at(0, 0, 2), 100.0f);
    EXPECT_NEAR(exr.at(24, 16, 0), 1 + 200 + 1000, 1e-2);
    EXPECT_NEAR(exr.at(24, 16, 1), 0.5 + 300 + 1000, 1e-2);
    EXPECT_NEAR(exr.at(24, 16, 2), 0 + 400 + 1000, 1e-2);
    for (float v : png.pixels)
      ASSERT_EQ(v, 1.0f); // everything saturates
  }
}

// Alpha exactly 0 and 1. With transparency "none" alpha is ignored: alpha 0
// renders exactly like alpha 1. With "linked-list" an alpha = 1 object is
// opaque (renders), an alpha < 1 object is transparent.
// TODO(transparency): transparency is not implemented yet; until it is, a
// transparent object must be a clear error ("... is not implemented yet").
// Once it lands this test checks the contract instead: an alpha = 0 object
// (c = 0 * c_src + 1 * c_dst) leaves the image exactly as without it.
Scene alpha_scene(float alpha, Transparency method) {
  Scene s = empty_scene(64, 48);
  s.render.transparency = method;
  Material back;
  back.kd = glm::vec3(0.3f, 0.6f, 0.2f);
  add_object(s, make_plane(8, 8), add_material(s, back),
             glm::rotate(glm::translate(glm::dmat4(1.0), {0, 0, -1}), glm::radians(90.0), glm::dvec3(1, 0, 0)));
  Material glass;
  glass.kd = glm::vec3(0.9f, 0.1f, 0.1f);
  glass.alpha = alpha;
  add_object(s, make_sphere(1.0, 32, 16), add_material(s, glass));
  s.lights.push_back(ambient_light(0.2f));
  s.lights.push_back(point_light({1, 2, 3}, 8.0f));
  return s;
}

TEST(ExtremeShading, AlphaExactlyZeroAndOne) {
  RenderResult opaque = render_float(alpha_scene(1.0f, Transparency::none));
  EXPECT_EQ(render_float(alpha_scene(0.0f, Transparency::none)).rgb, opaque.rgb);
  EXPECT_EQ(render_float(alpha_scene(0.5f, Transparency::none)).rgb, opaque.rgb);
  EXPECT_EQ(render_float(alpha_scene(1.0f, Transparency::linked_list)).rgb, opaque.rgb);
  Scene without = alpha_scene(1.0f, Transparency::none);
  without.objects.pop_back();
  RenderResult background_only = render_float(without);
  for (float alpha : {0.0f, 0.5f}) {
    Scene s = alpha_scene(alpha, Transparency::linked_list);
    ASSERT_TRUE(s.objects.back().transparent);
    try {
      RenderResult img = render_float(s);
      // Transparency implemented: the contract's blend.
      ASSERT_EQ(count_non_finite(img.rgb), 0u);
      if (alpha == 0.0f) {
        EXPECT_EQ(img.rgb, background_only.rgb) << "an alpha = 0 object must leave no trace";
      }
    } catch (const std::runtime_error& e) {
      std::string msg = e.what();
      EXPECT_NE(msg.find("transparency"), std::string::npos) << msg;
      EXPECT_NE(msg.find("not implemented"), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    }
  }
}

// Found by this suite (fixed in 0c46040: Gouraud colours divided by the 1/w
// plane): Gouraud colours were multiplied by the view depth d to undo the
// colour/w planes, but under an orthographic camera w = 1, so every Gouraud
// colour came out d times too bright (d = 5: an ambient-only floor of 0.05
// rendered as 0.25).
TEST(ExtremeShading, GouraudUnderAnOrthographicCamera) {
  Scene s = floor_from_above(0.0f);
  s.objects[0].shading = Shading::gouraud;
  RenderResult img = render_float(s);
  float worst = 0;
  for (float v : img.rgb)
    worst = std::max(worst, std::abs(v - 0.05f));
  EXPECT_LE(worst, 1e-6f) << "orthographic Gouraud colour " << pixel(img, 5, 5).r << " instead of 0.05";
}

// Found by this suite (fixed in 0c46040): a constant Gouraud colour (every
// vertex 0.7) was not reproduced under perspective: the shader multiplied the
// colour/w plane (from the unsnapped float vertices) by the depth d decoded
// from the visibility key (interpolated from the snapped vertices). The two
// disagree by the snapping (1/512 sample) times the relative depth gradient,
// which grows without bound towards a horizon: 1.6e-4 on a 4-unit floor,
// 1.3e-3 on a 400-unit floor. Dividing by the 1/w plane of the same basis is
// exact up to float rounding: 4.7e-6 now.
TEST(ExtremeShading, GouraudConstantColourIsInterpolatedExactly) {
  Scene s = empty_scene(64, 48);
  s.camera.eye = {0, 0.5, 6};
  s.camera.target = {0, 0.3, 0};
  s.camera.far = 1e5;
  Material m;
  m.ka = glm::vec3(0.7f);
  m.kd = glm::vec3(0.0f);
  add_object(s, make_plane(400, 400), add_material(s, m), glm::dmat4(1.0), Shading::gouraud);
  s.lights.push_back(ambient_light(1.0f));
  RenderResult img = render_float(s), ids = render_float(s, "triangle-id");
  float worst = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (decode_triangle_id(ids, x, y) >= 0)
        worst = std::max(worst, std::abs(pixel(img, x, y).r - 0.7f));
  // Float rounding of the plane evaluation (reference points of clipped
  // triangles lie up to the guard band away): ~1e-5 relative.
  EXPECT_LE(worst, 2e-5f * 0.7f) << "constant Gouraud colour 0.7";
}

} // namespace
} // namespace clr::test
