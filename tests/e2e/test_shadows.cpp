// Shadows end to end: each method's shadow mask (the `shadow` AOV: visibility
// of the first shadowed light) against the exact ray-cast visibility of the
// reference renderer at pixel centres, plus the failure modes that must be
// handled: acne at grazing light, peter-panning at contact, passes that must
// not run, maps that must not be rebuilt.
#include "render/feature_plan.hpp"
#include "support/reference_compare.hpp"
#include "support/scene_builder.hpp"

#include <algorithm>
#include <gtest/gtest.h>

namespace clr::test {
namespace {

Shadow map_shadow(int resolution, int pcf = 1) {
  Shadow s;
  s.method = ShadowMethod::map;
  s.resolution = resolution;
  s.pcf = pcf;
  return s;
}

// A unit box floating over a floor, lit from above by `light`.
Scene box_over_plane(Light light, double box_height = 0.8) {
  Scene s = empty_scene(160, 120);
  s.camera.eye = {0, 4.5, 4.5};
  s.camera.target = {0, 0, 0};
  Material m;
  m.kd = glm::vec3(0.7f);
  int mat = add_material(s, m);
  add_object(s, make_plane(8, 8), mat);
  add_object(s, make_cube({0.8, 0.8, 0.8}), mat, glm::translate(glm::dmat4(1.0), {0, box_height, 0}));
  s.lights.push_back(ambient_light(0.1f));
  s.lights.push_back(light);
  return s;
}

Light point_with(Shadow shadow, glm::dvec3 pos = {0.7, 3.5, 0.25}) {
  Light l = point_light(pos, 12.0f);
  l.shadow = shadow;
  return l;
}

struct MaskCompare {
  int floor_pixels = 0;   // pixels where the reference sees the floor
  int mismatches = 0;     // |vis - vis_ref| > 0.5 there
  int far_mismatches = 0; // ... farther than `band` pixels from the exact shadow boundary
  int shadowed = 0;       // reference umbra pixels on the floor
  int got_shadowed = 0;   // ... and the rasterizer's
};

// Unattenuated, unshadowed diffuse light per pixel (reference), ~ n.l:
// where it is ~0 (the terminator, surfaces facing away) visibility changes nothing.
std::vector<float> unshadowed_diffuse(Scene s) {
  for (Light& l : s.lights) {
    l.shadow.method = ShadowMethod::none;
    l.attenuation = {1, 0, 0}; // n.l alone decides, not the distance
  }
  ref::ReferenceOptions ro;
  ro.aov = ref::Aov::diffuse;
  ref::FloatImage d = ref::render_reference(s, ro);
  std::vector<float> out(d.pixels.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = d.pixels[3 * i] + d.pixels[3 * i + 1] + d.pixels[3 * i + 2];
  return out;
}

// Compares the shadow AOV on the pixels where the reference sees object
// `receiver` and the light reaches the surface (n.l not ~0).
MaskCompare compare_mask(const Scene& s, int receiver, int band) {
  Image got = render(s, "shadow");
  ref::ReferenceOptions ro;
  ro.aov = ref::Aov::shadow;
  ro.planar_shadows_on_plane_only = true;
  ref::FloatImage want = ref::render_reference(s, ro);
  std::vector<int> obj = reference_objects(s);
  std::vector<float> light = unshadowed_diffuse(s);
  float light_max = *std::max_element(light.begin(), light.end());
  int w = s.image.width, h = s.image.height;
  auto vis_ref = [&](int x, int y) { return want.pixels[3 * (std::size_t(y) * w + x)]; };
  MaskCompare r;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (obj[std::size_t(y) * w + x] != receiver || light[std::size_t(y) * w + x] < 0.05f * light_max)
        continue;
      ++r.floor_pixels;
      float v = got.at(x, y).r, vr = vis_ref(x, y);
      r.shadowed += vr < 0.5f;
      r.got_shadowed += v < 0.5f;
      if (std::abs(v - vr) <= 0.5f)
        continue;
      ++r.mismatches;
      bool near_boundary = false;
      for (int dy = -band; dy <= band && !near_boundary; ++dy)
        for (int dx = -band; dx <= band; ++dx) {
          int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, h - 1);
          // The shadow boundary, or the receiver's silhouette (a shadow edge
          // hidden under its caster still aliases next to it).
          near_boundary |= (vis_ref(xx, yy) < 0.5f) != (vr < 0.5f) || obj[std::size_t(yy) * w + xx] != receiver;
        }
      r.far_mismatches += !near_boundary;
    }
  return r;
}

TEST(Shadows, MapMatchesExactVisibilityUpToTheBoundary) {
  // Boundary error allowed per resolution: a 512 map's texel covers ~1.5 pixels
  // of this floor, a 2048 map's ~0.4.
  for (auto [res, band] : {std::pair{512, 3}, std::pair{2048, 1}}) {
    Scene s = box_over_plane(point_with(map_shadow(res)));
    MaskCompare r = compare_mask(s, 0, band);
    EXPECT_GT(r.shadowed, 300) << res;
    EXPECT_EQ(r.far_mismatches, 0) << res << ": " << r.mismatches << " mismatches";
  }
}

TEST(Shadows, SpotAndDirectionalMapsMatchExactVisibility) {
  Light spot = point_with(map_shadow(2048));
  spot.type = LightType::spot;
  spot.direction = glm::dvec3(-0.7, -3.5, -0.25);
  spot.cutoff_deg = 40;
  Light sun = directional_light({-0.4, -1.0, -0.3}, 0.8f);
  sun.shadow = map_shadow(2048);
  for (const Light& l : {spot, sun}) {
    MaskCompare r = compare_mask(box_over_plane(l), 0, 1);
    EXPECT_GT(r.shadowed, 200);
    EXPECT_EQ(r.far_mismatches, 0) << r.mismatches << " mismatches";
  }
}

TEST(Shadows, ShadowOnCurvedReceiver) {
  // A small cube over a big sphere: the shadow falls on the sphere.
  Scene s = empty_scene(160, 120);
  s.camera.eye = {0, 3.5, 4.0};
  s.camera.target = {0, 0, 0};
  int mat = add_material(s, Material{});
  add_object(s, make_sphere(1.2, 96, 48), mat);
  add_object(s, make_cube({0.4, 0.4, 0.4}), mat, glm::translate(glm::dmat4(1.0), {0.2, 1.9, 0.3}));
  s.lights.push_back(point_with(map_shadow(2048), {0.4, 4.0, 0.8}));
  MaskCompare r = compare_mask(s, 0, 2);
  EXPECT_GT(r.shadowed, 100);
  EXPECT_EQ(r.far_mismatches, 0) << r.mismatches << " mismatches";
}

TEST(Shadows, NoAcneAtGrazingLight) {
  // A lone plane lit at 85 and 89 degrees from its normal: nothing can shadow it.
  for (double deg : {85.0, 89.0}) {
    for (LightType type : {LightType::directional, LightType::spot}) {
      Scene s = empty_scene(128, 96);
      s.camera.eye = {0, 3, 4};
      int mat = add_material(s, Material{});
      add_object(s, make_plane(8, 8), mat);
      double a = glm::radians(deg);
      glm::dvec3 dir(-std::sin(a), -std::cos(a), 0.0);
      Light l = directional_light(dir, 1.0f);
      if (type == LightType::spot) {
        l.type = LightType::spot;
        l.position = -dir * 6.0;
        l.cutoff_deg = 30;
      }
      l.shadow = map_shadow(1024, 3);
      s.lights.push_back(l);
      Image vis = render(s, "shadow");
      std::vector<int> obj = reference_objects(s);
      int plane_pixels = 0;
      for (int y = 0; y < vis.h; ++y)
        for (int x = 0; x < vis.w; ++x)
          if (obj[std::size_t(y) * vis.w + x] == 0) {
            ++plane_pixels;
            ASSERT_EQ(vis.at(x, y).r, 1.0f) << deg << " degrees, pixel " << x << "," << y;
          }
      EXPECT_GT(plane_pixels, 5000);
    }
  }
}

TEST(Shadows, ContactShadowHasNoVisibleGap) {
  // The box rests on the floor: the floor right next to its base must be in
  // shadow where the exact visibility says so, within one pixel.
  Scene s = box_over_plane(point_with(map_shadow(2048), {1.5, 3.0, 0.2}), 0.4);
  // Close up on the far side of the base, where the shadow starts: ~3 mm per pixel.
  s.image.width = 200;
  s.image.height = 150;
  s.camera.eye = {-0.9, 0.45, -0.25};
  s.camera.target = {-0.4, 0.0, -0.1};
  s.camera.fov_y_deg = 30;
  MaskCompare r = compare_mask(s, 0, 1);
  EXPECT_GT(r.shadowed, 300);
  EXPECT_EQ(r.far_mismatches, 0) << r.mismatches << " mismatches";
}

TEST(Shadows, ThinCasterJustAboveTheFloorStillCasts) {
  // A one-sided plate 5 mm above the floor: a bias of a few texels would lift
  // its whole shadow off (peter-panning); the map must still show it.
  Scene s = empty_scene(160, 120);
  s.camera.eye = {0, 2.5, 2.5};
  int mat = add_material(s, Material{});
  add_object(s, make_plane(6, 6), mat);
  add_object(s, make_plane(0.8, 0.8), mat, glm::translate(glm::dmat4(1.0), {0, 0.005, 0}));
  s.objects.back().cull = Cull::none;
  // Low light: the shadow sticks out ~3 cm beyond the plate's edge.
  s.lights.push_back(point_with(map_shadow(2048), {3.0, 0.6, 0.3}));
  MaskCompare r = compare_mask(s, 0, 1);
  EXPECT_GT(r.shadowed, 25);
  EXPECT_EQ(r.far_mismatches, 0) << r.mismatches << " mismatches";
  // The shadow is a thin band, all boundary: its area must be there too.
  EXPECT_GE(r.got_shadowed, r.shadowed / 2) << "the shadow lifted off its caster";
}

TEST(Shadows, PcfGivesPartialVisibilityAtTheBoundaryOnly) {
  Scene hard = box_over_plane(point_with(map_shadow(512, 1)));
  Scene soft = box_over_plane(point_with(map_shadow(512, 5)));
  Image vh = render(hard, "shadow"), vs = render(soft, "shadow");
  int partial_hard = 0, partial_soft = 0;
  for (std::size_t i = 0; i < vh.rgb.size(); i += 3) {
    partial_hard += vh.rgb[i] > 0 && vh.rgb[i] < 1;
    partial_soft += vs.rgb[i] > 0 && vs.rgb[i] < 1;
  }
  EXPECT_EQ(partial_hard, 0);
  EXPECT_GT(partial_soft, 100);
  MaskCompare r = compare_mask(soft, 0, 4);
  EXPECT_EQ(r.far_mismatches, 0);
}

Shadow planar_shadow(glm::dvec4 plane = {0, 1, 0, 0}) {
  Shadow s;
  s.method = ShadowMethod::planar;
  s.plane = plane;
  return s;
}

TEST(PlanarShadows, ExactOnThePlaneAbsentElsewhere) {
  for (Light l : {point_with(planar_shadow()), directional_light({-0.4, -1.0, -0.3}, 0.8f)}) {
    l.shadow = planar_shadow();
    Scene s = box_over_plane(l);
    MaskCompare r = compare_mask(s, 0, 1);
    EXPECT_GT(r.shadowed, 200);
    EXPECT_EQ(r.far_mismatches, 0) << r.mismatches << " mismatches";
    // Off the plane (the box itself) nothing is ever shadowed by this method.
    Image vis = render(s, "shadow");
    std::vector<int> obj = reference_objects(s);
    for (std::size_t i = 0; i < obj.size(); ++i)
      if (obj[i] == 1) {
        ASSERT_EQ(vis.rgb[3 * i], 1.0f) << "pixel " << i;
      }
  }
}

TEST(PlanarShadows, OverlappingCastersDarkenOnce) {
  // Two boxes whose shadows overlap: the overlap has exactly the colour of a
  // single shadow (a mask, not repeated blending).
  Scene s = box_over_plane(point_with(planar_shadow(), {0.0, 4.0, 0.0}));
  int mat = s.objects[1].material_override;
  add_object(s, make_cube({0.8, 0.8, 0.8}), mat, glm::translate(glm::dmat4(1.0), {0.3, 1.8, 0.2}));
  Image color = render(s), vis = render(s, "shadow");
  glm::vec3 shadow_colour(-1.0f);
  int shadowed = 0;
  std::vector<int> obj = reference_objects(s);
  for (int y = 0; y < color.h; ++y)
    for (int x = 0; x < color.w; ++x)
      if (obj[std::size_t(y) * color.w + x] == 0 && vis.at(x, y).r == 0.0f) {
        glm::vec3 c = color.at(x, y);
        // The floor is unlit (ambient only) in shadow: one value everywhere.
        if (shadow_colour.r < 0)
          shadow_colour = c;
        ASSERT_NEAR(c.r, shadow_colour.r, 1e-6f) << x << "," << y;
        ++shadowed;
      }
  EXPECT_GT(shadowed, 300);
}

TEST(PlanarShadows, CastersBehindTheLightCastNothing) {
  // The light sits between the floor and the box: the box is "behind" it.
  Scene s = box_over_plane(point_with(planar_shadow(), {0.0, 0.6, 0.0}), 1.5);
  Image vis = render(s, "shadow");
  std::vector<int> obj = reference_objects(s);
  int surface = 0;
  for (std::size_t i = 0; i < obj.size(); ++i)
    if (obj[i] >= 0) { // background pixels hold 0 in every AOV
      ++surface;
      ASSERT_EQ(vis.rgb[3 * i], 1.0f) << "pixel " << i;
    }
  EXPECT_GT(surface, 5000);
}

TEST(PlanarShadows, ClippedToTheReceiversExtent) {
  // A small floor: the projected shadow reaches beyond it, but only the floor
  // is darkened; the background stays background.
  Scene s = empty_scene(120, 90);
  s.camera.eye = {0, 5, 3};
  int mat = add_material(s, Material{});
  add_object(s, make_plane(1.5, 1.5), mat);
  add_object(s, make_cube({0.6, 0.6, 0.6}), mat, glm::translate(glm::dmat4(1.0), {0.2, 1.0, 0.1}));
  s.lights.push_back(point_with(planar_shadow(), {1.2, 2.0, 0.6}));
  Image color = render(s);
  std::vector<int> obj = reference_objects(s);
  for (std::size_t i = 0; i < obj.size(); ++i)
    if (obj[i] < 0) {
      ASSERT_EQ(glm::vec3(color.rgb[3 * i], color.rgb[3 * i + 1], color.rgb[3 * i + 2]), s.image.background);
    }
  MaskCompare r = compare_mask(s, 0, 1);
  EXPECT_GT(r.shadowed, 50);
  EXPECT_EQ(r.far_mismatches, 0);
}

Shadow volume_shadow() {
  Shadow s;
  s.method = ShadowMethod::volume;
  return s;
}

TEST(ShadowVolumes, ExactExceptOnTheShadowBoundary) {
  // Exact hard shadows: mismatches only on pixels whose neighbours disagree.
  Light sun = directional_light({-0.4, -1.0, -0.3}, 0.8f);
  sun.shadow = volume_shadow();
  for (const Light& l : {point_with(volume_shadow()), sun}) {
    MaskCompare r = compare_mask(box_over_plane(l), 0, 1);
    EXPECT_GT(r.shadowed, 200);
    EXPECT_EQ(r.far_mismatches, 0) << r.mismatches << " mismatches";
  }
  // A sphere over the plane, and its shadow on a curved receiver.
  Scene s = empty_scene(160, 120);
  s.camera.eye = {0, 3.5, 4.0};
  int mat = add_material(s, Material{});
  add_object(s, make_sphere(1.2, 64, 32), mat);
  add_object(s, make_sphere(0.3, 24, 12), mat, glm::translate(glm::dmat4(1.0), {0.2, 1.9, 0.3}));
  s.lights.push_back(point_with(volume_shadow(), {0.4, 4.0, 0.8}));
  MaskCompare r = compare_mask(s, 0, 1);
  EXPECT_GT(r.shadowed, 100);
  EXPECT_EQ(r.far_mismatches, 0) << r.mismatches << " mismatches";
}

// The volumes' far points lie on a face plane of the receivers' box, just
// beyond it, where every caster moves towards that face along the light's
// rays (host/render/shadow_setup.cpp): for a light above the scene, the
// plane under the floor; a light with casters on both sides of it keeps the
// far reach. The tests above and below check the images with the plane.
TEST(ShadowVolumes, VolumesEndOnAPlaneJustBeyondTheReceivers) {
  Light sun = directional_light({-0.4, -1.0, -0.3}, 0.8f);
  sun.shadow = volume_shadow();
  for (const Light& l : {point_with(volume_shadow()), sun}) {
    const Scene s = box_over_plane(l);
    const glm::dvec4 plane = make_feature_plan(s).shadows.slots.at(0).volume_far_plane;
    EXPECT_EQ(glm::dvec3(plane), glm::dvec3(0, -1, 0)); // the bottom face, outward
    // n.x + w = 0 at y = -w along -y: just under the floor (y = 0), within
    // 2 % of the scene's diagonal.
    EXPECT_LT(plane.w, 0.0);
    EXPECT_GT(plane.w, -0.02 * 12.0);
  }
  // A point light between the floor and the box lies inside the casters' box:
  // no face has every caster beyond the light, so the far reach stays.
  const Scene inside = box_over_plane(point_with(volume_shadow(), {0.0, 0.3, 0.0}));
  EXPECT_EQ(make_feature_plan(inside).shadows.slots.at(0).volume_far_plane, glm::dvec4(0.0));
  // A light just above the box: the bottom face serves again.
  const Scene above = box_over_plane(point_with(volume_shadow(), {0.0, 1.5, 0.0}));
  EXPECT_EQ(glm::dvec3(make_feature_plan(above).shadows.slots.at(0).volume_far_plane), glm::dvec3(0, -1, 0));
  MaskCompare r = compare_mask(above, 0, 1);
  EXPECT_GT(r.shadowed, 200);
  EXPECT_EQ(r.far_mismatches, 0) << r.mismatches << " mismatches";
}

TEST(ShadowVolumes, CameraInsideAShadowVolume) {
  // The eye sits in the box's shadow, under it: z-fail must still count right.
  Scene s = box_over_plane(point_with(volume_shadow(), {0.0, 4.0, 0.0}), 1.6);
  s.camera.eye = {0.05, 0.5, 0.1};
  s.camera.target = {1.5, 0.0, 1.0};
  s.camera.fov_y_deg = 70;
  MaskCompare r = compare_mask(s, 0, 1);
  EXPECT_GT(r.shadowed, 500);
  EXPECT_EQ(r.far_mismatches, 0) << r.mismatches << " mismatches";
}

TEST(ShadowVolumes, OpenMeshCastsAsTwoSidedSheet) {
  // Documented behaviour for meshes with boundary edges: every caster triangle
  // shadows as a two-sided sheet, whichever side faces the light: a one-sided
  // plate and an open bowl cast exactly the shadow the reference casts.
  Scene s = empty_scene(160, 120);
  s.camera.eye = {0, 4.0, 3.5};
  int mat = add_material(s, Material{});
  add_object(s, make_plane(8, 8), mat);
  // The plate faces down (away from the light): it still casts.
  add_object(s, make_plane(1.0, 1.0), mat,
             glm::rotate(glm::translate(glm::dmat4(1.0), {-1.0, 1.0, 0.0}), glm::radians(180.0), glm::dvec3(1, 0, 0)));
  s.objects.back().cull = Cull::none;
  Mesh bowl = make_sphere(0.5, 32, 16);
  bowl.triangles.resize(bowl.triangles.size() / 2); // the upper half: open at the equator
  add_object(s, bowl, mat, glm::translate(glm::dmat4(1.0), {1.0, 1.0, 0.0}));
  s.objects.back().cull = Cull::none;
  s.lights.push_back(point_with(volume_shadow(), {0.0, 4.0, 0.5}));
  MaskCompare r = compare_mask(s, 0, 1);
  EXPECT_GT(r.shadowed, 300);
  EXPECT_EQ(r.far_mismatches, 0) << r.mismatches << " mismatches";
}

TEST(SoftShadows, AreaLightHasUmbraAndPenumbraLikeTheReference) {
  // A 1 x 1 area light of 16 samples: each sample its own volume (or map);
  // the mean visibility must match the reference's (same sample pattern).
  for (ShadowMethod method : {ShadowMethod::volume, ShadowMethod::map}) {
    Light l = point_with(method == ShadowMethod::volume ? volume_shadow() : map_shadow(1024), {0.3, 3.0, 0.2});
    l.direction = {0, -1, 0};
    l.area = AreaLight{{1.0, 1.0}, 16};
    Scene s = box_over_plane(l);
    Image got = render(s, "shadow");
    ref::ReferenceOptions ro;
    ro.aov = ref::Aov::shadow;
    ref::FloatImage want = ref::render_reference(s, ro);
    std::vector<int> obj = reference_objects(s);
    int umbra = 0, penumbra = 0, off = 0;
    for (std::size_t i = 0; i < obj.size(); ++i) {
      if (obj[i] != 0)
        continue;
      float v = got.rgb[3 * i], vr = want.pixels[3 * i];
      umbra += vr == 0.0f;
      penumbra += vr > 0.0f && vr < 1.0f;
      // One sample's boundary may fall either way per pixel: 1/16 (two for maps).
      off += std::abs(v - vr) > (method == ShadowMethod::volume ? 1.0f : 2.0f) / 16.0f + 1e-4f;
    }
    EXPECT_GT(umbra, 100);
    EXPECT_GT(penumbra, 300);
    EXPECT_LT(off, penumbra / 20) << "pixels off by more than one sample's share";
  }
}

bool has_stage(const RenderStats& st, const std::string& prefix) {
  for (const StageTime& t : st.stages)
    if (t.stage.rfind(prefix, 0) == 0)
      return true;
  return false;
}

// A shadow map's stage is one line of --stats with its kernels beneath it:
// the parts are the depth-only stages and add up to the stage.
TEST(Shadows, ShadowMapStageListsItsKernelsAsParts) {
  Scene m = box_over_plane(point_with(map_shadow(256)));
  Renderer r;
  r.render(m);
  const StageTime* map = nullptr;
  for (const StageTime& t : r.stats().stages) {
    if (t.stage == "shadow map: light 1")
      map = &t;
    else
      EXPECT_TRUE(t.parts.empty()) << t.stage;
  }
  ASSERT_NE(map, nullptr);
  std::vector<std::string> names;
  double sum = 0;
  int launches = 0;
  for (const StageTime& p : map->parts) {
    names.push_back(p.stage);
    sum += p.ms;
    launches += p.launches;
  }
  for (const char* stage : {"vertex", "setup", "bin", "raster"})
    EXPECT_NE(std::find(names.begin(), names.end(), stage), names.end()) << stage;
  EXPECT_EQ(launches, map->launches);
  EXPECT_NEAR(sum, map->ms, 1e-9 * std::max(1.0, map->ms));
  EXPECT_NE(r.stats().describe().find("\n    raster: "), std::string::npos);
}

TEST(Shadows, MethodNoneRunsNoShadowPass) {
  Scene s = box_over_plane(point_with(Shadow{}));
  Renderer r;
  r.render(s);
  EXPECT_FALSE(has_stage(r.stats(), "shadow"));
  Scene m = box_over_plane(point_with(map_shadow(256)));
  r.render(m);
  EXPECT_TRUE(has_stage(r.stats(), "shadow map: light 1"));
}

TEST(Shadows, StaticLightMapIsBuiltOnceAcrossFrames) {
  Scene s = box_over_plane(point_with(map_shadow(512)));
  Renderer r;
  r.prepare(s);
  RenderResult first = r.render_frame();
  EXPECT_TRUE(has_stage(r.stats(), "shadow map"));
  Camera moved = s.camera;
  moved.eye = {1.0, 4.0, 4.8};
  r.render_frame(&moved);
  EXPECT_FALSE(has_stage(r.stats(), "shadow map")) << "rebuilt although nothing it depends on changed";
  RenderResult again = r.render_frame();
  EXPECT_EQ(first.rgb, again.rgb); // the reused map gives the same image
}

// Rebuilding maps every frame skips storing empty map tiles that already hold
// only CLEAR (raster.cl's tile state): the same renderer, after a scene whose
// caster filled other tiles of the same atlas, must give a fresh renderer's
// image on every rebuilt frame.
TEST(Shadows, RebuiltMapsForgetTheCastersOfAnEarlierScene) {
  Scene tall = box_over_plane(point_with(map_shadow(512)), 2.2); // near the light: a big footprint
  Scene low = box_over_plane(point_with(map_shadow(512)), 0.8);
  Renderer fresh;
  RenderResult want = fresh.render(low);
  Renderer reused;
  reused.render(tall);
  reused.prepare(low);
  Renderer::FrameOptions rebuild;
  rebuild.rebuild_shadow_maps = true;
  for (int frame = 0; frame < 3; ++frame) {
    RenderResult got = reused.render_frame(nullptr, rebuild);
    ASSERT_TRUE(has_stage(reused.stats(), "shadow map"));
    ASSERT_EQ(got.rgb, want.rgb) << "frame " << frame;
  }
}

} // namespace
} // namespace clr::test
