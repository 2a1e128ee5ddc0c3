// Cut-outs (alpha_mode "mask") end to end, on scenes/lecture/35-shadow-map-cutout.json at
// 160 x 100, one sample per pixel: a panel with round holes (map_d
// scenes/textures/holes-mask.png) in front of a floor, casting a shadow-map
// shadow under a directional light.
//  - against the reference renderer (whose camera and shadow rays make the
//    same alpha test, host/reference/texture_lookup.cpp: cut_out) away from
//    every edge (of the holes, the silhouettes and the shadows): the shadow
//    map's depth-only raster lets the light through the holes exactly where
//    the exact shadow rays pass;
//  - the holes show in the panel (the floor behind it) and in its shadow
//    (lit floor), as counted against the same scene with the panel opaque;
//  - shadow volumes treat the masked caster as opaque (docs/scene-format-extensions.md);
//  - the AOVs show the holes too: normal, depth, albedo, shadow and
//    triangle-id match the reference, which cuts the same holes.
#include "render/feature_plan.hpp"
#include "support/reference_compare.hpp"
#include "support/test_paths.hpp"

#include <fstream>
#include <gtest/gtest.h>

namespace clr::test {
namespace {

constexpr int kW = 160, kH = 100;

Scene cutout_scene(const std::vector<std::string>& more = {}) {
  std::vector<std::string> o = {"image.width=160", "image.height=100", "render.samples=1"};
  o.insert(o.end(), more.begin(), more.end());
  return load_scene_file(source_dir() / "scenes/lecture/35-shadow-map-cutout.json", o);
}

Scene opaque_panel(Scene s) {
  for (Material& m : s.materials)
    if (m.masked())
      m.alpha_mode = AlphaMode::opaque;
  return s;
}

Image image_of(const ref::FloatImage& f) {
  return {f.width, f.height, f.pixels};
}

float max_channel_difference(const Image& a, const Image& b, int x, int y) {
  const glm::vec3 d = glm::abs(a.at(x, y) - b.at(x, y));
  return std::max({d.x, d.y, d.z});
}

// 1 where the 3x3 neighbourhood holds no edge: the 1-sample and 4-sample
// reference agree there (an edge of a hole, a silhouette or a shadow makes
// the pixel's average differ from its centre's value).
std::vector<std::uint8_t> away_from_edges(const Image& one, const Image& sixteen) {
  std::vector<std::uint8_t> edge(std::size_t(kW) * kH, 0), keep(edge.size(), 0);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      edge[std::size_t(y) * kW + x] = max_channel_difference(one, sixteen, x, y) > 1.0f / 255.0f;
  for (int y = 1; y + 1 < kH; ++y)
    for (int x = 1; x + 1 < kW; ++x) {
      bool any = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          any |= edge[std::size_t(y + dy) * kW + x + dx] != 0;
      keep[std::size_t(y) * kW + x] = !any;
    }
  return keep;
}

TEST(Cutouts, PlanCompilesTheAlphaTestOnlyForMaskedScenes) {
  const FeaturePlan masked = make_feature_plan(cutout_scene());
  EXPECT_TRUE(masked.alpha_mask);
  EXPECT_TRUE(masked.shadow_alpha_mask);
  const auto has = [](const PlannedProgram& p, const char* d) {
    return std::find(p.defines.begin(), p.defines.end(), d) != p.defines.end();
  };
  EXPECT_TRUE(has(masked.program("raster.cl"), "CLR_ALPHA_MASK"));
  EXPECT_TRUE(has(masked.program("raster.cl", "depth-only"), "CLR_ALPHA_MASK"));
  const FeaturePlan opaque = make_feature_plan(opaque_panel(cutout_scene()));
  EXPECT_FALSE(opaque.alpha_mask);
  EXPECT_TRUE(opaque.program("raster.cl").defines.empty());
  EXPECT_EQ(opaque.program("raster.cl", "depth-only").defines, depth_only_defines());
  // Volumes treat masked casters as opaque: no depth-only alpha test.
  const FeaturePlan volume = make_feature_plan(cutout_scene({"lights[1].shadow.method=volume"}));
  EXPECT_TRUE(volume.alpha_mask);
  EXPECT_FALSE(volume.shadow_alpha_mask);
}

TEST(Cutouts, HolesInThePanelAndItsShadowMatchTheReference) {
  const Scene s = cutout_scene();
  const Image got = render(s);
  ref::ReferenceOptions o;
  o.samples = 1;
  const ref::FloatImage want = ref::render_reference(s, o);
  o.samples = 4;
  const std::vector<std::uint8_t> smooth = away_from_edges(image_of(want), image_of(ref::render_reference(s, o)));
  const MaskedError e = masked_error(got, want, smooth);
  // Away from edges the rasterizer's float lighting against the double
  // reference: measured max 6e-8 over 14.0k pixels.
  std::printf("cut-out vs reference: max %.2g over %d pixels\n", e.max_abs, e.pixels);
  EXPECT_GT(e.pixels, kW * kH * 3 / 4);
  EXPECT_LT(e.max_abs, 1e-4f) << "PSNR " << e.psnr;
  // On every pixel (edges included: a sample on a hole's or the shadow map's
  // edge may go either way): measured 8 of 16000 pixels off by more than 1.5/255.
  const MaskedError all = masked_error(got, want, {});
  std::printf("all pixels: %d of %d off by more than 1.5/255\n", all.over, all.pixels);
  EXPECT_LT(all.over, kW * kH / 200) << "PSNR " << all.psnr;

  // The holes: floor seen through the panel, and light through its shadow.
  const Scene opaque = opaque_panel(s);
  const Image solid = render(opaque);
  const std::vector<int> objects = reference_objects(opaque); // 0 floor, 1 panel
  int through_panel = 0, through_shadow = 0, ref_through_panel = 0, ref_through_shadow = 0;
  const ref::FloatImage want_solid = ref::render_reference(opaque, {.samples = 1});
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const int obj = objects[std::size_t(y) * kW + x];
      const bool changed = max_channel_difference(got, solid, x, y) > 0.05f;
      const bool ref_changed = max_channel_difference(image_of(want), image_of(want_solid), x, y) > 0.05f;
      const bool brighter = got.at(x, y).x > solid.at(x, y).x + 0.05f;
      through_panel += obj == 1 && changed;
      through_shadow += obj == 0 && brighter;
      ref_through_panel += obj == 1 && ref_changed;
      ref_through_shadow += obj == 0 && ref_changed;
      if (obj == 0 && !brighter) { // elsewhere on the floor the shadow is the solid panel's
        ASSERT_LT(max_channel_difference(got, solid, x, y), 1e-6f) << x << ", " << y;
      }
    }
  std::printf("holes: %d pixels in the panel (reference %d), %d in its shadow (reference %d)\n", through_panel,
              ref_through_panel, through_shadow, ref_through_shadow);
  EXPECT_GT(through_panel, 100); // measured 135 (reference 135)
  EXPECT_GT(through_shadow, 60); // measured 81 (reference 79)
  EXPECT_NEAR(through_panel, ref_through_panel, ref_through_panel / 20);
  EXPECT_NEAR(through_shadow, ref_through_shadow, ref_through_shadow / 20);
}

TEST(Cutouts, ShadowVolumesTreatMaskedCastersAsOpaque) {
  const Scene s = cutout_scene({"lights[1].shadow.method=volume"});
  const Scene opaque = opaque_panel(s);
  const Image got = render(s), solid = render(opaque);
  const std::vector<int> objects = reference_objects(opaque);
  int floor = 0, panel_holes = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const int obj = objects[std::size_t(y) * kW + x];
      if (obj == 0) { // the floor, its shadow solid
        ++floor;
        ASSERT_EQ(got.at(x, y), solid.at(x, y)) << x << ", " << y;
      }
      panel_holes += obj == 1 && max_channel_difference(got, solid, x, y) > 0.05f;
    }
  EXPECT_GT(floor, kW * kH / 4);
  EXPECT_GT(panel_holes, 100); // the panel itself still has its holes
}

// A mesh object's `alpha_mode` makes its MTL's map_d a cut-out: the image is
// bit-identical to the same quad under a scene material with the same
// factors, map and mode.
TEST(Cutouts, MtlMapDWithTheObjectsAlphaModeCutsTheSameHoles) {
  const std::filesystem::path dir = scratch_dir("cutouts/mtl-alpha-mode");
  const std::string mask = (source_dir() / "scenes/textures/holes-mask.png").string();
  std::ofstream(dir / "panel.mtl") << "newmtl panel\nKa 0.5 0.5 0.5\nKd 0.85 0.45 0.15\nKs 0.2 0.2 0.2\nNs 20\n"
                                   << "map_d " << mask << "\n";
  std::ofstream(dir / "panel.obj") << "mtllib panel.mtl\nv -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\n"
                                   << "vt 0 1\nvt 1 1\nvt 1 0\nvt 0 0\nvn 0 1 0\nusemtl panel\n"
                                   << "f 1/1/1 4/4/1 3/3/1\nf 1/1/1 3/3/1 2/2/1\n";
  const auto scene = [&](const std::string& object) {
    return load_scene_text(R"({"format": "clraster-scene/1",
      "image": {"width": 96, "height": 64, "background": [0.5, 0.6, 0.8]},
      "camera": {"eye": [0, 2.5, 1.5], "target": [0, 0, 0]},
      "materials": {"floor": {"kd": 0.7},
                    "panel": {"ka": 0.5, "kd": [0.85, 0.45, 0.15], "ks": 0.2, "ns": 20, "map_d": ")" +
                               mask + R"(", "alpha_mode": "mask"}},
      "lights": [{"type": "ambient", "color": 0.3}, {"type": "directional", "direction": [-0.3, -1, -0.2]}],
      "objects": [{"primitive": "plane", "size": [6, 6], "material": "floor", "transform": {"translate": [0, -0.5, 0]}},
                  )" + object + R"(]})",
                           dir, "scene.json");
  };
  const Scene from_mtl = scene(R"({"mesh": "panel.obj", "alpha_mode": "mask", "alpha_cutoff": 0.5})");
  const Scene from_scene = scene(R"({"mesh": "panel.obj", "material": "panel"})");
  const Scene blended = scene(R"({"mesh": "panel.obj"})");
  ASSERT_TRUE(make_feature_plan(from_mtl).alpha_mask);
  EXPECT_FALSE(make_feature_plan(blended).alpha_mask); // the MTL's map_d alone blends
  const Image a = render(from_mtl), b = render(from_scene);
  EXPECT_EQ(a.rgb, b.rgb);
  int holes = 0; // pixels where the floor shows through the panel
  const Image solid = render(scene(R"({"mesh": "panel.obj", "alpha_mode": "opaque"})"));
  for (int y = 0; y < a.h; ++y)
    for (int x = 0; x < a.w; ++x)
      holes += max_channel_difference(a, solid, x, y) > 0.05f;
  EXPECT_GT(holes, 50);
}

// Every AOV runs the alpha test: through the holes it shows the floor (its
// normal, depth, albedo, id), as the reference does; with the panel opaque
// the same pixels show the panel.
TEST(Cutouts, AovsShowWhatLiesBehindTheHoles) {
  const Scene s = cutout_scene();
  for (const char* aov : {"normal", "depth", "albedo", "shadow", "triangle-id"}) {
    EXPECT_TRUE(make_feature_plan(s, {.aov = aov}).alpha_mask) << aov;
    ref::ReferenceOptions o;
    o.samples = 1;
    o.aov = ref::parse_aov(aov).value();
    const ref::FloatImage want = ref::render_reference(s, o);
    o.samples = 4;
    const std::vector<std::uint8_t> smooth =
        std::string(aov) == "triangle-id" ? std::vector<std::uint8_t>{}
                                          : away_from_edges(image_of(want), image_of(ref::render_reference(s, o)));
    const Image got = render(s, aov);
    const MaskedError e = masked_error(got, want, smooth);
    const Image solid = render(opaque_panel(s), aov);
    int holes = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        holes += max_channel_difference(got, solid, x, y) > 1e-3f;
    std::printf("%s AOV: max %.2g over %d pixels, %d over 1.5/255; %d pixels differ from the opaque panel's\n", aov,
                e.max_abs, e.pixels, e.over, holes);
    // A triangle-id pixel is one id or another (no edge mask): only a few
    // samples on a hole's rim may go either way.
    if (std::string(aov) == "triangle-id")
      EXPECT_LT(e.over, kW * kH / 200) << aov;
    else // depth: float against double at depths up to ~10 (as Aov.DepthMatchesTheReference)
      EXPECT_LT(e.max_abs, std::string(aov) == "depth" ? 5e-4f : 1e-4f) << aov;
    // The holes: 135 pixels of the panel in the colour image; the shadow AOV
    // also shows the light through the shadow's holes.
    EXPECT_GT(holes, 100) << aov;
  }
}

} // namespace
} // namespace clr::test
