// Textured surfaces end to end against the reference renderer, whose texture
// lookups are bilinear in level 0 (host/reference/texture_lookup.cpp) and
// whose many samples per pixel integrate the texture over the pixel:
//  - a magnified texture on an oblique plane matches the reference at the
//    pixel centres (the renderer's trilinear is level 0 bilinear there), so
//    texture coordinates, their orientation and the filter agree exactly;
//  - a checkerboard floor at a grazing angle against the 64-sample reference:
//    anisotropic filtering is closest to it, then trilinear (blurred), and
//    nearest and bilinear (aliased) are furthest (the accuracy knob's order).
//  - the albedo and diffuse AOVs carry the texture as the reference's do;
//  - Gouraud and flat objects multiply their interpolated (or per-face)
//    diffuse and specular terms and their emission by the maps per sample,
//    shadowed lights included, as the reference does;
//  - the footprint-integrated reference (texture_samples) equals the
//    supersampled one inside a surface.
#include "render/feature_plan.hpp"
#include "scene/primitives.hpp"
#include "scene/texture_load.hpp"
#include "support/reference_compare.hpp"
#include "support/scene_builder.hpp"

#include <gtest/gtest.h>
#include <random>

namespace clr::test {
namespace {

std::shared_ptr<TextureImage> texture_of(TextureImage::Level base) {
  auto t = std::make_shared<TextureImage>();
  t->source = "<procedural>";
  t->levels = build_mip_pyramid(std::move(base));
  return t;
}

std::shared_ptr<TextureImage> random_colours(int side, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.2f, 1.0f);
  TextureImage::Level base{side, side, {}};
  for (int i = 0; i < side * side; ++i)
    base.texels.emplace_back(unit(rng), unit(rng), unit(rng), 1.0f);
  return texture_of(std::move(base));
}

std::shared_ptr<TextureImage> checkerboard(int side, int checks) {
  TextureImage::Level base{side, side, {}};
  const int cell = side / checks;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x)
      base.texels.emplace_back(glm::vec3((x / cell + y / cell) % 2 ? 0.05f : 0.9f), 1.0f);
  return texture_of(std::move(base));
}

// An oblique plane under an 8 x 8 texture of random colours, magnified.
Scene magnified_plane() {
  Scene s = empty_scene(160, 120);
  s.camera.eye = {0.3, 1.6, 2.2};
  s.camera.target = {0, 0, 0};
  Material m;
  m.kd = glm::vec3(0.9f, 0.8f, 0.7f);
  m.ka = m.kd;
  m.maps.kd = random_colours(8, 3);
  m.maps.wrap = TextureWrap::mirror;
  add_object(s, make_plane(2.6, 2.2), add_material(s, m));
  s.lights.push_back(ambient_light(0.3f));
  s.lights.push_back(directional_light({-0.3, -1, -0.5}, 0.7f));
  return s;
}

TEST(Textures, MagnifiedTextureMatchesTheReferenceAtPixelCentres) {
  const Scene s = magnified_plane();
  ASSERT_TRUE(make_feature_plan(s).textures);
  const Image img = render(s);
  ref::ReferenceOptions o;
  o.samples = 1;
  const ref::FloatImage want = ref::render_reference(s, o);
  const MaskedError e = masked_error(img, want, interior_pixels(s));
  EXPECT_GT(e.pixels, 8000);
  // Float texture coordinates and weights against double: well under 1e-3
  // of a texel difference of up to 0.8 (measured 9e-7).
  std::printf("magnified: max %.2g over %d pixels\n", e.max_abs, e.pixels);
  EXPECT_LT(e.max_abs, 2e-4f) << "PSNR " << e.psnr;
}

// The AOVs the maps change sample them as the colour does: the albedo (kd
// times map_kd) and the diffuse term of the magnified plane match the
// reference at pixel centres.
TEST(Textures, AlbedoAndDiffuseAovsCarryTheTexture) {
  const Scene s = magnified_plane();
  for (const char* aov : {"albedo", "diffuse"}) {
    ref::ReferenceOptions o;
    o.samples = 1;
    o.aov = ref::parse_aov(aov).value();
    const MaskedError e = masked_error(render(s, aov), ref::render_reference(s, o), interior_pixels(s));
    std::printf("%s AOV: max %.2g over %d pixels\n", aov, e.max_abs, e.pixels);
    EXPECT_GT(e.pixels, 8000) << aov;
    EXPECT_LT(e.max_abs, 2e-4f) << aov;
  }
}

// The magnified plane lit per vertex or per face, with map_kd, map_ks and
// map_ke, a point light near it (a highlight the vertices interpolate) and a
// directional light with a shadow map (a second colour set).
Scene mapped_plane(Shading shading) {
  Scene s = magnified_plane();
  Material& m = s.materials.back();
  m.ks = glm::vec3(0.6f, 0.5f, 0.4f);
  m.ns = 12.0f;
  m.ke = glm::vec3(0.15f, 0.1f, 0.05f);
  m.maps.ks = random_colours(8, 5);
  m.maps.ke = random_colours(8, 7);
  s.objects.back().shading = shading;
  s.lights.push_back(point_light({0.4, 0.9, 0.6}, 0.8f));
  s.lights[1].shadow.method = ShadowMethod::map;
  return s;
}

TEST(Textures, GouraudAndFlatObjectsMultiplyTheirLightingByTheMaps) {
  for (Shading shading : {Shading::gouraud, Shading::flat}) {
    const Scene s = mapped_plane(shading);
    ASSERT_EQ(make_feature_plan(s).color_parts, 2);
    ref::ReferenceOptions o;
    o.samples = 1;
    const ref::FloatImage want = ref::render_reference(s, o);
    const MaskedError e = masked_error(render(s), want, interior_pixels(s));
    // Float lighting and lookups against double (measured 8e-6 and 9e-6).
    std::printf("%s with maps: max %.2g over %d pixels\n", shading == Shading::flat ? "flat" : "gouraud", e.max_abs,
                e.pixels);
    EXPECT_GT(e.pixels, 8000);
    EXPECT_LT(e.max_abs, 5e-5f) << "PSNR " << e.psnr;
    // What the test tells apart: the same object without its maps is far off.
    Scene plain = s;
    plain.materials.back().maps = {};
    const ref::FloatImage unmapped = ref::render_reference(plain, o);
    const auto as_image = [](const ref::FloatImage& f) { return Image{f.width, f.height, f.pixels}; };
    EXPECT_GT(masked_error(as_image(unmapped), want, interior_pixels(s)).max_abs, 0.1f);
    // The albedo AOV is kd times map_kd in every model.
    ref::ReferenceOptions a = o;
    a.aov = ref::parse_aov("albedo").value();
    EXPECT_LT(masked_error(render(s, "albedo"), ref::render_reference(s, a), interior_pixels(s)).max_abs, 2e-4f);
  }
  // Phong objects sample the maps themselves: their colour sets stay whole.
  EXPECT_EQ(make_feature_plan(mapped_plane(Shading::phong)).color_parts, 1);
}

// A Gouraud object without maps shades the same whether or not the program
// splits the colour sets for another, textured one.
TEST(Textures, UntexturedGouraudObjectIsUnchangedBesideATexturedOne) {
  Scene alone = mapped_plane(Shading::gouraud);
  alone.materials.back().maps = {};
  Scene beside = alone;
  Material textured = mapped_plane(Shading::gouraud).materials.back();
  add_object(beside, make_plane(0.2, 0.2), add_material(beside, textured), glm::translate(glm::dmat4(1.0), {0, -5, 0}),
             Shading::gouraud);
  ASSERT_EQ(make_feature_plan(alone).color_parts, 1);
  ASSERT_EQ(make_feature_plan(beside).color_parts, 2);
  const Image b = render(alone);
  ref::FloatImage want;
  want.width = b.w, want.height = b.h, want.pixels = b.rgb;
  const MaskedError e = masked_error(render(beside), want, interior_pixels(alone));
  EXPECT_GT(e.pixels, 8000);
  EXPECT_LT(e.max_abs, 1e-6f); // the sum's order changes, not its terms
}

// A 200 x 200 floor whose coordinates run 0..16 over it, under a camera 1
// unit above it looking at the horizon.
Scene checker_floor(TextureFilter filter) {
  Scene s = empty_scene(160, 90);
  s.camera.eye = {0, 1, 0};
  s.camera.target = {0, 0.75, -10};
  s.camera.fov_y_deg = 50;
  s.camera.far = 400;
  s.render.texture_filter = filter;
  s.render.anisotropy = 16;
  Material m;
  m.kd = m.ka = glm::vec3(1.0f);
  m.maps.kd = checkerboard(256, 16);
  Mesh floor = make_plane(200, 200);
  for (glm::vec2& uv : floor.uvs)
    uv *= 16.0f;
  add_object(s, floor, add_material(s, m));
  s.lights.push_back(ambient_light(1.0f));
  return s;
}

TEST(Textures, GrazingCheckerboardOrdersTheFiltersAgainstTheIntegratedReference) {
  ref::ReferenceOptions o;
  o.samples = 64; // 8 x 8 bilinear lookups of level 0 per pixel
  const Scene base = checker_floor(TextureFilter::trilinear);
  const ref::FloatImage want = ref::render_reference(base, o);
  const std::vector<std::uint8_t> mask = interior_pixels(base);
  std::map<TextureFilter, MaskedError> err;
  for (TextureFilter f :
       {TextureFilter::nearest, TextureFilter::bilinear, TextureFilter::trilinear, TextureFilter::anisotropic})
    err[f] = masked_error(render(checker_floor(f)), want, mask);
  for (const auto& [f, e] : err)
    std::printf("filter %d: PSNR %.2f dB, max %.3f over %d pixels\n", int(f), e.psnr, e.max_abs, e.pixels);
  const double aniso = err[TextureFilter::anisotropic].psnr, tri = err[TextureFilter::trilinear].psnr;
  EXPECT_GT(err[TextureFilter::anisotropic].pixels, 5000);
  // Measured (PSNR against the 64-sample reference, 13588 floor pixels):
  // nearest 16.7 dB, bilinear 17.5, trilinear 24.6, anisotropic 16 33.9.
  EXPECT_GT(aniso, tri + 5.0);
  EXPECT_GT(tri, err[TextureFilter::nearest].psnr + 3.0);
  EXPECT_GT(tri, err[TextureFilter::bilinear].psnr + 3.0);
  EXPECT_GT(aniso, 30.0);
}

// ReferenceOptions::texture_samples (the study's ground truth for the
// filters): one geometry sample per pixel whose maps are averaged over 8 x 8
// rays meeting the triangle's plane equals, inside the floor, the 64-sample
// reference (the same rays, each shaded) up to double rounding; the plain
// 1-sample reference (one lookup) is far from both.
TEST(Textures, FootprintReferenceEqualsTheSupersampledOneInsideASurface) {
  const Scene s = checker_floor(TextureFilter::trilinear);
  ref::ReferenceOptions supersampled, footprint, point;
  supersampled.samples = 64;
  footprint.samples = 1;
  footprint.texture_samples = 64;
  point.samples = 1;
  const ref::FloatImage want = ref::render_reference(s, supersampled);
  const std::vector<std::uint8_t> mask = interior_pixels(s);
  const auto as_image = [](const ref::FloatImage& f) { return Image{f.width, f.height, f.pixels}; };
  const MaskedError e = masked_error(as_image(ref::render_reference(s, footprint)), want, mask);
  const MaskedError p = masked_error(as_image(ref::render_reference(s, point)), want, mask);
  std::printf("footprint reference: max %.2g; one lookup: max %.3f, over %d pixels\n", e.max_abs, p.max_abs, e.pixels);
  EXPECT_GT(e.pixels, 5000);
  EXPECT_LT(e.max_abs, 1e-5f);
  EXPECT_GT(p.max_abs, 0.2f);
}

} // namespace
} // namespace clr::test
