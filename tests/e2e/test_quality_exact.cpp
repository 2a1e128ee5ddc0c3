// The `exact` quality preset (host/render/quality_preset.hpp) against the
// reference renderer's ideal image of the *unmodified* scene: per-sample
// Phong at the true hit, exact hard shadows, every transparent layer, at
// 16 samples per pixel (the preset's sample count, so both images average the
// same sample grid). Each feature has its own stated tolerance; each test also
// checks that the scene without the preset misses it, so the test would catch
// a preset that changed nothing. docs/accuracy.md has the numbers on larger
// scenes (bench/quality_study.py).
#include "render/quality_preset.hpp"
#include "support/reference_compare.hpp"
#include "support/scene_builder.hpp"

#include <gtest/gtest.h>

namespace clr::test {
namespace {

ref::FloatImage ideal_reference(const Scene& s) {
  ref::ReferenceOptions ro;
  ro.follow_shading_model = false; // every object per-sample Phong at the true hit
  ro.samples = 16;
  return ref::render_reference(s, ro);
}

Scene exact(Scene s) {
  apply_quality_preset(s, "exact");
  return s;
}

Material shiny(glm::vec3 kd, float alpha = 1.0f) {
  Material m;
  m.kd = kd;
  m.ka = kd * 0.3f;
  m.ks = glm::vec3(0.6f);
  m.ns = 60;
  m.alpha = alpha;
  return m;
}

// Coarse curved surfaces, flat and Gouraud shaded, screen-linear, one sample,
// under a close point light: every shading knob set to its cheapest.
Scene coarse_shading_scene() {
  Scene s = empty_scene(112, 72);
  s.camera.eye = {0, 1.6, 4.2};
  s.camera.target = {0, 0.5, 0};
  s.render.perspective_correct = false;
  add_object(s, make_sphere(0.7, 10, 5), add_material(s, shiny({0.8f, 0.2f, 0.15f})),
             glm::translate(glm::dmat4(1.0), {-0.9, 0.7, 0}), Shading::flat);
  add_object(s, make_torus(0.55, 0.25, 12, 6), add_material(s, shiny({0.8f, 0.6f, 0.15f})),
             glm::rotate(glm::translate(glm::dmat4(1.0), {0.9, 0.7, 0.1}), glm::radians(70.0), glm::dvec3(1, 0, 0)),
             Shading::gouraud);
  // Two large triangles ending in front of the eye: screen-linear interpolation shows.
  add_object(s, make_plane(5, 4), add_material(s, shiny({0.5f, 0.55f, 0.6f})),
             glm::translate(glm::dmat4(1.0), {0, 0, -0.5}), Shading::gouraud);
  s.lights.push_back(ambient_light(0.08f));
  s.lights.push_back(point_light({0.3, 2.0, 1.4}, 4.0f));
  s.lights.push_back(directional_light({1, -2, -1.5}, 0.3f));
  return s;
}

TEST(QualityExact, ShadingMatchesIdealPhongAwayFromSilhouettes) {
  Scene s = coarse_shading_scene();
  ref::FloatImage want = ideal_reference(s);
  std::vector<std::uint8_t> interior = interior_pixels(s);
  MaskedError e = masked_error(render(exact(s)), want, interior);
  RecordProperty("exact_shading_psnr", std::to_string(e.psnr));
  RecordProperty("exact_shading_max", std::to_string(e.max_abs));
  ASSERT_GT(e.pixels, 112 * 72 / 3);
  // Tolerance: PSNR over 45 dB away from silhouettes, and no channel off by
  // more than 2e-4 (float shading against double; measured 112 dB, 2.3e-5).
  EXPECT_GT(e.psnr, 45.0);
  EXPECT_LT(e.max_abs, 2e-4f);
  // The same triangles flat/Gouraud and screen-linear (at 16 samples too) are far off.
  Scene coarse_scene = s;
  coarse_scene.render.samples = 16;
  MaskedError coarse = masked_error(render(coarse_scene), want, interior);
  RecordProperty("coarse_shading_psnr", std::to_string(coarse.psnr));
  EXPECT_LT(coarse.psnr, 30.0); // measured 17 dB
}

Shadow shadow_of(ShadowMethod method, int resolution = 2048, int pcf = 1) {
  Shadow sh;
  sh.method = method;
  sh.resolution = resolution;
  sh.pcf = pcf;
  return sh;
}

// A box and a sphere over a floor; a point light with a coarse soft shadow
// map and a spot light with planar shadows (which miss the box's shadow on
// the sphere).
Scene shadow_scene() {
  Scene s = empty_scene(112, 84);
  s.camera.eye = {0, 3.8, 4.2};
  s.camera.target = {0, 0.3, 0};
  int grey = add_material(s, shiny({0.6f, 0.6f, 0.65f}));
  add_object(s, make_plane(6, 6), grey);
  add_object(s, make_cube({0.7, 0.7, 0.7}), add_material(s, shiny({0.7f, 0.3f, 0.2f})),
             glm::translate(glm::dmat4(1.0), {-0.3, 1.1, 0.1}));
  add_object(s, make_sphere(0.5, 32, 16), add_material(s, shiny({0.2f, 0.4f, 0.8f})),
             glm::translate(glm::dmat4(1.0), {0.5, 0.5, 0.4}));
  s.lights.push_back(ambient_light(0.1f));
  Light point = point_light({0.8, 3.6, 0.9}, 10.0f);
  point.shadow = shadow_of(ShadowMethod::map, 256, 5);
  s.lights.push_back(point);
  Light spot = point_light({-2.2, 3.0, 1.2}, 9.0f, {0.7f, 0.8f, 1.0f});
  spot.type = LightType::spot;
  spot.direction = glm::normalize(glm::dvec3(2.2, -3.0, -1.2));
  spot.cutoff_deg = 35;
  spot.shadow = shadow_of(ShadowMethod::planar);
  spot.shadow.plane = {0, 1, 0, 0};
  s.lights.push_back(spot);
  return s;
}

TEST(QualityExact, ShadowsExactExceptBoundaryPixels) {
  Scene s = shadow_scene();
  ref::FloatImage want = ideal_reference(s);
  std::vector<std::uint8_t> mask = interior_pixels(s);
  std::vector<std::uint8_t> b1 = shadow_boundary(s, 1), b2 = shadow_boundary(s, 2);
  int boundary = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    boundary += mask[i] && (b1[i] || b2[i]);
    mask[i] = mask[i] && !b1[i] && !b2[i];
  }
  ASSERT_GT(boundary, 100) << "the scene should have visible shadow edges";
  // Tolerance: off the shadow boundary (and the silhouettes) the visibility is
  // exactly the reference's, so the colour differs by float shading alone:
  // 2e-4 per channel, PSNR over 60 dB (measured 1.2e-5, 112 dB).
  MaskedError e = masked_error(render(exact(s)), want, mask);
  RecordProperty("exact_shadow_max", std::to_string(e.max_abs));
  RecordProperty("exact_shadow_psnr", std::to_string(e.psnr));
  ASSERT_GT(e.pixels, 112 * 84 / 3);
  EXPECT_LT(e.max_abs, 2e-4f);
  EXPECT_GT(e.psnr, 60.0);
  // The map's wide PCF blur and the planar light's missing shadow on the sphere
  // fall outside that band (at 16 samples too).
  Scene approx_scene = s;
  approx_scene.render.samples = 16;
  MaskedError approx = masked_error(render(approx_scene), want, mask);
  RecordProperty("approx_shadow_max", std::to_string(approx.max_abs));
  EXPECT_GT(approx.max_abs, 0.02f); // measured 0.042
}

// Ten transparent spheres in a row along the view direction over an opaque
// floor: up to 20 layers per pixel, more than the default 16.
Scene deep_glass_scene(Transparency method, int max_layers) {
  Scene s = empty_scene(96, 72);
  s.camera.eye = {0.25, 0.9, 5.0};
  s.camera.target = {0, 0.5, 0};
  s.render.transparency = method;
  s.render.max_layers = max_layers;
  add_object(s, make_plane(6, 8), add_material(s, shiny({0.5f, 0.55f, 0.6f})));
  for (int i = 0; i < 10; ++i) {
    glm::vec3 kd(0.2f + 0.07f * float(i), 0.9f - 0.06f * float(i), 0.3f + 0.05f * float(i % 3));
    Object& o = add_object(s, make_sphere(0.45, 32, 16), add_material(s, shiny(kd, 0.12f + 0.02f * float(i))),
                           glm::translate(glm::dmat4(1.0), {0.06 * i, 0.55, 1.6 - 0.42 * i}));
    o.cull = Cull::none;
    o.casts_shadows = false;
  }
  s.lights.push_back(ambient_light(0.15f));
  s.lights.push_back(point_light({1.5, 3.0, 3.0}, 12.0f));
  return s;
}

TEST(QualityExact, TransparencyWithin1e4OnInteriorPixels) {
  Scene s = deep_glass_scene(Transparency::linked_list, 16);
  ref::FloatImage want = ideal_reference(s); // every layer
  // Interior: no silhouette of any layer within a pixel.
  std::vector<std::uint8_t> interior = interior_pixels(s, true);
  MaskedError e = masked_error(render(exact(s)), want, interior, 1e-4f);
  RecordProperty("exact_transparency_max", std::to_string(e.max_abs));
  ASSERT_GT(e.pixels, 96 * 72 / 4);
  // Tolerance: 1e-4 in linear colour (float shading and blending of up to 20
  // layers; measured 3e-6).
  EXPECT_LT(e.max_abs, 1e-4f);
  // Keeping only 16 layers (the scene's; the tail beyond them is folded, an
  // approximation: measured 4.5e-4) or blending by weights (0.16) is not within it.
  for (Transparency m : {Transparency::linked_list, Transparency::weighted}) {
    Scene approx_scene = deep_glass_scene(m, 16);
    approx_scene.render.samples = 16;
    MaskedError approx = masked_error(render(approx_scene), want, interior, 1e-4f);
    RecordProperty(m == Transparency::weighted ? "weighted_max" : "linked_list_16_max", std::to_string(approx.max_abs));
    EXPECT_GT(approx.max_abs, 2e-4f) << int(m);
  }
}

} // namespace
} // namespace clr::test
