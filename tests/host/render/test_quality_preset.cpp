// apply_quality_preset: each preset rewrites exactly the knobs docs/accuracy.md
// lists, keeps everything else (geometry, materials, lights' positions, area
// sample counts, transparency "none"), and rejects unknown names.
#include "render/quality_preset.hpp"
#include "scene/scene_load.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace clr {
namespace {

// A scene touching every knob: flat, gouraud and phong objects, one light of
// each shadow method (map 4096 PCF 5, volume, planar, none), an area light
// with 9 samples, screen-linear interpolation, sorted transparency.
Scene knob_scene(const char* transparency = "sorted") {
  nlohmann::json doc = nlohmann::json::parse(R"({
    "format": "clraster-scene/1",
    "image": { "width": 64, "height": 48 },
    "camera": { "eye": [0, 2, 6], "target": [0, 0, 0] },
    "materials": { "glass": { "kd": 0.5, "alpha": 0.4 } },
    "lights": [
      { "type": "ambient", "color": 0.1 },
      { "type": "point", "position": [2, 4, 2], "intensity": 10,
        "shadow": { "method": "map", "resolution": 4096, "pcf": 5, "bias": 0.01 } },
      { "type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "cutoff": 30,
        "shadow": { "method": "volume" } },
      { "type": "directional", "direction": [-1, -2, -1],
        "shadow": { "method": "planar", "plane": [0, 1, 0, 0] } },
      { "type": "point", "position": [-2, 3, 1] },
      { "type": "point", "position": [1, 3, -2], "area": { "size": [1, 1], "samples": 9 },
        "shadow": { "method": "map", "resolution": 512 } }
    ],
    "objects": [
      { "primitive": "sphere", "shading": "flat" },
      { "primitive": "torus", "shading": "gouraud", "material": "glass" },
      { "primitive": "plane", "size": [10, 10] }
    ],
    "render": { "transparency": { "method": "sorted", "max_layers": 8 }, "samples": 1,
                "perspective_correct": false }
  })");
  doc["render"]["transparency"]["method"] = transparency;
  return load_scene_json(doc, ".", "<knob scene>");
}

TEST(QualityPreset, Names) {
  EXPECT_EQ(quality_preset_names(), (std::vector<std::string>{"draft", "balanced", "exact"}));
}

TEST(QualityPreset, UnknownNameThrows) {
  Scene s = knob_scene();
  try {
    apply_quality_preset(s, "ultra");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown quality preset 'ultra' (one of draft, balanced, exact)");
  }
  EXPECT_EQ(s.render.samples, 1); // untouched
}

TEST(QualityPreset, Exact) {
  Scene s = knob_scene();
  apply_quality_preset(s, "exact");
  EXPECT_EQ(s.render.samples, 16);
  EXPECT_TRUE(s.render.perspective_correct);
  for (const Object& o : s.objects)
    EXPECT_EQ(o.shading, Shading::phong);
  EXPECT_EQ(s.render.transparency, Transparency::linked_list);
  EXPECT_EQ(s.render.max_layers, 256);
  EXPECT_EQ(s.lights[0].shadow.method, ShadowMethod::none); // ambient
  EXPECT_EQ(s.lights[1].shadow.method, ShadowMethod::volume);
  EXPECT_EQ(s.lights[2].shadow.method, ShadowMethod::volume);
  EXPECT_EQ(s.lights[3].shadow.method, ShadowMethod::volume);
  EXPECT_EQ(s.lights[4].shadow.method, ShadowMethod::none); // unshadowed stays so
  EXPECT_EQ(s.lights[5].shadow.method, ShadowMethod::volume);
  ASSERT_TRUE(s.lights[5].area);
  EXPECT_EQ(s.lights[5].area->samples, 9); // the soft shadow being approximated
}

TEST(QualityPreset, Balanced) {
  Scene s = knob_scene();
  apply_quality_preset(s, "balanced");
  EXPECT_EQ(s.render.samples, 4);
  EXPECT_TRUE(s.render.perspective_correct);
  EXPECT_EQ(s.objects[0].shading, Shading::flat); // shading models kept
  EXPECT_EQ(s.objects[1].shading, Shading::gouraud);
  EXPECT_EQ(s.objects[2].shading, Shading::phong);
  EXPECT_EQ(s.render.transparency, Transparency::linked_list);
  EXPECT_EQ(s.render.max_layers, 16);
  for (int i : {1, 2, 3, 5}) {
    EXPECT_EQ(s.lights[std::size_t(i)].shadow.method, ShadowMethod::map) << i;
    EXPECT_EQ(s.lights[std::size_t(i)].shadow.pcf, 3) << i;
  }
  EXPECT_EQ(s.lights[1].shadow.resolution, 4096); // the scene's, being >= 2048
  EXPECT_EQ(s.lights[2].shadow.resolution, 2048); // was volume
  EXPECT_EQ(s.lights[3].shadow.resolution, 2048); // was planar
  EXPECT_EQ(s.lights[5].shadow.resolution, 2048); // raised from 512
  ASSERT_TRUE(s.lights[1].shadow.bias);
  EXPECT_DOUBLE_EQ(*s.lights[1].shadow.bias, 0.01); // bias kept
  EXPECT_EQ(s.lights[4].shadow.method, ShadowMethod::none);
  EXPECT_EQ(s.lights[5].area->samples, 9);
}

TEST(QualityPreset, Draft) {
  Scene s = knob_scene();
  s.render.samples = 16;
  apply_quality_preset(s, "draft");
  EXPECT_EQ(s.render.samples, 1);
  EXPECT_FALSE(s.render.perspective_correct); // kept
  EXPECT_EQ(s.objects[0].shading, Shading::flat);
  EXPECT_EQ(s.objects[1].shading, Shading::gouraud);
  EXPECT_EQ(s.render.transparency, Transparency::weighted);
  for (int i : {1, 2, 3, 5}) {
    EXPECT_EQ(s.lights[std::size_t(i)].shadow.method, ShadowMethod::map) << i;
    EXPECT_EQ(s.lights[std::size_t(i)].shadow.resolution, 1024) << i;
    EXPECT_EQ(s.lights[std::size_t(i)].shadow.pcf, 1) << i;
  }
  EXPECT_EQ(s.lights[4].shadow.method, ShadowMethod::none);
  EXPECT_EQ(s.lights[5].area->samples, 9);
}

TEST(QualityPreset, TransparencyNoneIsKept) {
  for (const char* preset : {"draft", "balanced", "exact"}) {
    Scene s = knob_scene("none");
    apply_quality_preset(s, preset);
    EXPECT_EQ(s.render.transparency, Transparency::none) << preset;
  }
}

// The scene-wide filter follows the preset (docs/accuracy.md, "texture
// filter"); a material's own filter and anisotropy stay.
TEST(QualityPreset, TextureFilter) {
  const struct {
    const char* preset;
    TextureFilter filter;
    int anisotropy;
  } want[] = {{"draft", TextureFilter::bilinear, 2},
              {"balanced", TextureFilter::trilinear, 2},
              {"exact", TextureFilter::anisotropic, 16}};
  for (const auto& w : want) {
    Scene s = knob_scene();
    s.render.texture_filter = TextureFilter::nearest;
    s.render.anisotropy = 2;
    s.materials[0].maps.filter = TextureFilter::nearest;
    s.materials[0].maps.anisotropy = 4;
    apply_quality_preset(s, w.preset);
    EXPECT_EQ(s.render.texture_filter, w.filter) << w.preset;
    EXPECT_EQ(s.render.anisotropy, w.anisotropy) << w.preset;
    EXPECT_EQ(s.materials[0].maps.filter, TextureFilter::nearest) << w.preset;
    EXPECT_EQ(s.materials[0].maps.anisotropy, 4) << w.preset;
  }
}

TEST(QualityPreset, GeometryMaterialsAndLightsUntouched) {
  for (const char* preset : {"draft", "balanced", "exact"}) {
    Scene before = knob_scene(), s = knob_scene();
    apply_quality_preset(s, preset);
    ASSERT_EQ(s.objects.size(), before.objects.size());
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
      EXPECT_EQ(s.objects[i].mesh->triangles.size(), before.objects[i].mesh->triangles.size());
      EXPECT_EQ(s.objects[i].model, before.objects[i].model);
      EXPECT_EQ(s.objects[i].cull, before.objects[i].cull);
      EXPECT_EQ(s.objects[i].casts_shadows, before.objects[i].casts_shadows);
    }
    ASSERT_EQ(s.lights.size(), before.lights.size());
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
      EXPECT_EQ(s.lights[i].type, before.lights[i].type);
      EXPECT_EQ(s.lights[i].position, before.lights[i].position);
      EXPECT_EQ(s.lights[i].intensity, before.lights[i].intensity);
    }
    EXPECT_EQ(s.materials.size(), before.materials.size());
    EXPECT_EQ(s.image.width, before.image.width);
    EXPECT_EQ(s.render.reflection, before.render.reflection);
  }
}

TEST(QualityPreset, Idempotent) {
  for (const char* preset : {"draft", "balanced", "exact"}) {
    Scene once = knob_scene(), twice = knob_scene();
    apply_quality_preset(once, preset);
    apply_quality_preset(twice, preset);
    apply_quality_preset(twice, preset);
    EXPECT_EQ(once.render.samples, twice.render.samples) << preset;
    EXPECT_EQ(once.render.max_layers, twice.render.max_layers) << preset;
    for (std::size_t i = 0; i < once.lights.size(); ++i) {
      EXPECT_EQ(once.lights[i].shadow.method, twice.lights[i].shadow.method) << preset << i;
      EXPECT_EQ(once.lights[i].shadow.resolution, twice.lights[i].shadow.resolution) << preset << i;
    }
  }
}

} // namespace
} // namespace clr
