// The feature plan decides, per scene, which passes run, which buffers exist
// and which -D variant of every kernel program is built. Each row of the table
// below is an in-memory scene with the EXACT plan it must get: the passes (in
// order), the buffer names (in order) and every program's whole define list
// (compared sorted), so a missing or an extra pass, buffer or define fails.
// Per-sample buffer sizes are checked against the sample grid.
//
// The expected define lists are built from two sets per row: the lighting set
// L (light types, specular, attenuation, Blinn) and the shading set S
// (shadows, AOV, interpolation, shading models, colour sets); the plan gives
// shade.cl L+S, vertex.cl L+S only when vertex_light / face_light run (else
// none), setup.cl none, the transparency programs L+S plus
// CLR_HAS_TRANSPARENCY, and one light-view variant per shadow method present
// (see expected_programs). Geometric AOVs have no L and no shading-model set.
#include "clr_shared.h"
#include "render/feature_plan.hpp"
#include "support/scene_builder.hpp"

#include <algorithm>
#include <functional>
#include <gtest/gtest.h>
#include <map>
#include <string>
#include <vector>

namespace clr::test {
namespace {

using Strings = std::vector<std::string>;

constexpr int kW = 64, kH = 48;

Light spot_light(glm::dvec3 pos, glm::dvec3 dir, double cutoff_deg, float intensity) {
  Light l;
  l.type = LightType::spot;
  l.position = pos;
  l.direction = glm::normalize(dir);
  l.cutoff_deg = cutoff_deg;
  l.exponent = 2;
  l.intensity = intensity;
  return l;
}

Material matte() {
  Material m;
  m.kd = glm::vec3(0.6f);
  m.ka = glm::vec3(0.2f);
  m.ks = glm::vec3(0.0f); // no specular unless a row asks for it
  return m;
}

Material shiny() {
  Material m = matte();
  m.ks = glm::vec3(0.5f);
  m.ns = 40;
  return m;
}

Material glass(float alpha) {
  Material m = matte();
  m.alpha = alpha;
  return m;
}

// The base of every row: an opaque matte floor and sphere (Phong), ambient +
// one point light (default attenuation, no shadow), 64x48, 1 sample.
// Lights: [0] ambient, [1] point; floor is object 0 (in the plane y = 0).
Scene base_scene() {
  Scene s = empty_scene(kW, kH);
  s.camera.eye = {0, 2, 5};
  s.camera.target = {0, 0.5, 0};
  int m = add_material(s, matte());
  add_object(s, make_plane(6, 6), m);
  add_object(s, make_sphere(0.6, 16, 8), m, glm::translate(glm::dmat4(1.0), {0, 0.6, 0}));
  s.lights.push_back(ambient_light(0.1f));
  s.lights.push_back(point_light({2, 3, 2}, 10.0f));
  return s;
}

// The camera-view passes every scene has, around `extra` in the middle.
Strings passes_with(const Strings& before_camera, const Strings& after_camera, const Strings& after_shade = {},
                    const std::string& output = "output") {
  Strings p = before_camera;
  p.push_back("camera view: vertex, setup, bin, raster");
  p.insert(p.end(), after_camera.begin(), after_camera.end());
  p.push_back("shade");
  p.insert(p.end(), after_shade.begin(), after_shade.end());
  p.push_back(output);
  return p;
}

// Buffer names in plan order: `shadow_and_oit` first, then the ones every
// scene has, then `colour_sets` (vtx_colors for Gouraud, tri_colors for flat),
// then the geometry inputs, the output and the host copies.
Strings buffers_with(const Strings& shadow_and_oit = {}, const Strings& colour_sets = {}) {
  Strings b = shadow_and_oit;
  for (const char* n : {"vis", "color", "vtx", "setup_tris", "bin_tri_ids"})
    b.push_back(n);
  b.insert(b.end(), colour_sets.begin(), colour_sets.end());
  for (const char* n : {"scene geometry", "output image", "scene geometry", "image read-back"})
    b.push_back(n);
  return b;
}

Strings cat(Strings a, const Strings& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Program file -> expected defines, from the row's lighting and shading sets.
bool contains(const Strings& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// Programs are keyed "file" for the camera view and "file [variant]" for the
// light-view specialisations.
std::map<std::string, Strings> expected_programs(const Strings& L, const Strings& S,
                                                 Transparency oit = Transparency::none, int max_layers = 16) {
  // vertex.cl needs the feature defines only for vertex_light / face_light.
  bool per_vertex_or_face = contains(S, "CLR_HAS_GOURAUD") || contains(S, "CLR_HAS_FLAT");
  std::map<std::string, Strings> p = {
      {"clear.cl", {}},  {"vertex.cl", per_vertex_or_face ? cat(L, S) : Strings{}},
      {"setup.cl", {}},  {"bin.cl", {}},
      {"raster.cl", {}}, {"shade.cl", cat(L, S)},
      {"output.cl", {}},
  };
  bool maps = contains(S, "CLR_HAS_SHADOW_MAP"), planar = contains(S, "CLR_HAS_PLANAR_SHADOW"),
       volume = contains(S, "CLR_HAS_SHADOW_VOLUME");
  if (maps) {
    p["vertex.cl [depth-only]"] = {"CLR_DEPTH_ONLY"};
    p["raster.cl [depth-only]"] = {"CLR_DEPTH_ONLY"};
  }
  if (maps || planar || volume)
    p["setup.cl [depth-only]"] = {"CLR_DEPTH_ONLY"};
  if (planar) {
    p["shadow_planar.cl"] = {};
    p["raster.cl [mask]"] = {"CLR_RASTER_MASK"};
  }
  if (volume) {
    p["shadow_volume.cl"] = {};
    p["raster.cl [stencil]"] = {"CLR_RASTER_STENCIL"};
  }
  Strings oit_defines = cat(cat(L, S), {"CLR_HAS_TRANSPARENCY"});
  if (oit == Transparency::linked_list) {
    p["oit_insert.cl"] = oit_defines;
    p["resolve.cl"] = {"CLR_MAX_LAYERS=" + std::to_string(max_layers)};
  }
  if (oit == Transparency::sorted)
    p["oit_sorted.cl"] = oit_defines;
  if (oit == Transparency::weighted)
    p["oit_weighted.cl"] = oit_defines;
  return p;
}

struct PlanCase {
  std::string name;
  std::function<Scene()> scene;
  std::string aov; // PlanOptions::aov
  Strings passes;
  Strings buffers;
  std::map<std::string, Strings> programs;
  int samples_log2 = 0;
  // Exact sizes of some buffers (bytes); vis and color are checked for every row.
  std::map<std::string, std::uint64_t> sizes = {};
};

const Strings kPhong = {"CLR_HAS_PHONG"};
const Strings kPoint = {"CLR_HAS_POINT"};
const std::uint64_t kSamples = std::uint64_t(kW) * kH;

std::vector<PlanCase> plan_cases() {
  std::vector<PlanCase> c;

  c.push_back({"OpaquePhongPointLight", [] { return base_scene(); }, "", passes_with({}, {}), buffers_with(),
               expected_programs(kPoint, kPhong)});

  c.push_back({"ShadowMethodNoneHasNoShadowPass",
               [] {
                 Scene s = base_scene();
                 s.lights[1].shadow.method = ShadowMethod::none;
                 s.lights[1].shadow.resolution = 1024;
                 s.lights[1].shadow.pcf = 5;
                 s.lights.push_back(spot_light({0, 4, 0}, {0, -1, 0}, 30, 5.0f));
                 s.lights.back().shadow.method = ShadowMethod::none;
                 return s;
               },
               "", passes_with({}, {}), buffers_with(), expected_programs({"CLR_HAS_POINT", "CLR_HAS_SPOT"}, kPhong)});

  c.push_back({"TransparencyMethodsOnAnOpaqueSceneDoNothing",
               [] {
                 Scene s = base_scene();
                 s.render.transparency = Transparency::linked_list; // no object has alpha < 1
                 return s;
               },
               "", passes_with({}, {}), buffers_with(), expected_programs(kPoint, kPhong)});

  c.push_back({"SpotLightOnly",
               [] {
                 Scene s = base_scene();
                 s.lights[1] = spot_light({0, 4, 0}, {0, -1, 0}, 30, 8.0f);
                 return s;
               },
               "", passes_with({}, {}), buffers_with(), expected_programs({"CLR_HAS_SPOT"}, kPhong)});

  c.push_back({"DirectionalOnlyIgnoresItsAttenuation",
               [] {
                 Scene s = base_scene();
                 s.lights[1] = directional_light({-1, -2, -1}, 1.0f);
                 s.lights[1].attenuation = {1, 0.5, 0}; // meaningless for a directional light
                 return s;
               },
               "", passes_with({}, {}), buffers_with(), expected_programs({"CLR_HAS_DIRECTIONAL"}, kPhong)});

  c.push_back({"AmbientOnlyHasNoLightCodeAndNoSpecular",
               [] {
                 Scene s = base_scene();
                 s.lights.pop_back();
                 s.materials[std::size_t(s.objects[1].material_override)] = shiny(); // ks > 0 but no light
                 return s;
               },
               "", passes_with({}, {}), buffers_with(), expected_programs({}, kPhong)});

  c.push_back({"CustomAttenuation",
               [] {
                 Scene s = base_scene();
                 s.lights[1].attenuation = {1, 0.2, 0.05};
                 return s;
               },
               "", passes_with({}, {}), buffers_with(),
               expected_programs({"CLR_HAS_POINT", "CLR_HAS_ATTENUATION"}, kPhong)});

  c.push_back({"DefaultAttenuationOnSpotAndPoint",
               [] {
                 Scene s = base_scene();
                 s.lights[1].attenuation = {0, 0, 1}; // the contract's default, written out
                 s.lights.push_back(spot_light({0, 4, 0}, {0, -1, 0}, 30, 5.0f));
                 return s;
               },
               "", passes_with({}, {}), buffers_with(), expected_programs({"CLR_HAS_POINT", "CLR_HAS_SPOT"}, kPhong)});

  c.push_back({"CustomAttenuationOnASpot",
               [] {
                 Scene s = base_scene();
                 s.lights.push_back(spot_light({0, 4, 0}, {0, -1, 0}, 30, 5.0f));
                 s.lights.back().attenuation = {0, 1, 0};
                 return s;
               },
               "", passes_with({}, {}), buffers_with(),
               expected_programs({"CLR_HAS_POINT", "CLR_HAS_SPOT", "CLR_HAS_ATTENUATION"}, kPhong)});

  c.push_back({"SpecularPhong",
               [] {
                 Scene s = base_scene();
                 s.objects[1].material_override = add_material(s, shiny());
                 return s;
               },
               "", passes_with({}, {}), buffers_with(),
               expected_programs({"CLR_HAS_POINT", "CLR_HAS_SPECULAR"}, kPhong)});

  c.push_back({"SpecularBlinnPhong",
               [] {
                 Scene s = base_scene();
                 s.objects[1].material_override = add_material(s, shiny());
                 s.render.reflection = Reflection::blinn_phong;
                 return s;
               },
               "", passes_with({}, {}), buffers_with(),
               expected_programs({"CLR_HAS_POINT", "CLR_HAS_SPECULAR", "CLR_BLINN"}, kPhong)});

  c.push_back({"BlinnPhongWithoutSpecularHasNoBlinnCode",
               [] {
                 Scene s = base_scene();
                 s.render.reflection = Reflection::blinn_phong;
                 return s;
               },
               "", passes_with({}, {}), buffers_with(), expected_programs(kPoint, kPhong)});

  c.push_back({"SpecularFromAPerTriangleMaterial",
               [] {
                 Scene s = base_scene();
                 Mesh m = make_cube({1, 1, 1});
                 Object& o = add_object(s, m, 0, glm::translate(glm::dmat4(1.0), {1.5, 0.5, 0}));
                 // No object override: the mesh's own materials, one triangle shiny.
                 Mesh per_tri = *o.mesh;
                 per_tri.tri_material.assign(per_tri.triangles.size(), 0);
                 per_tri.tri_material[5] = std::uint32_t(add_material(s, shiny()));
                 o.mesh = std::make_shared<Mesh>(per_tri);
                 o.material_override = -1;
                 return s;
               },
               "", passes_with({}, {}), buffers_with(),
               expected_programs({"CLR_HAS_POINT", "CLR_HAS_SPECULAR"}, kPhong)});

  c.push_back({"Gouraud",
               [] {
                 Scene s = base_scene();
                 for (Object& o : s.objects)
                   o.shading = Shading::gouraud;
                 return s;
               },
               "", passes_with({}, {"vertex_light"}), buffers_with({}, {"vtx_colors"}),
               expected_programs(kPoint, {"CLR_HAS_GOURAUD"})});

  c.push_back({"Flat",
               [] {
                 Scene s = base_scene();
                 for (Object& o : s.objects)
                   o.shading = Shading::flat;
                 return s;
               },
               "", passes_with({}, {"face_light"}), buffers_with({}, {"tri_colors"}),
               expected_programs(kPoint, {"CLR_HAS_FLAT"})});

  c.push_back({"AllThreeShadingModels",
               [] {
                 Scene s = base_scene();
                 s.objects[0].shading = Shading::flat;
                 add_object(s, make_torus(0.5, 0.2, 16, 8), 1, glm::translate(glm::dmat4(1.0), {-1.5, 0.3, 0}),
                            Shading::gouraud);
                 return s;
               },
               "", passes_with({}, {"vertex_light", "face_light"}), buffers_with({}, {"vtx_colors", "tri_colors"}),
               expected_programs(kPoint, {"CLR_HAS_PHONG", "CLR_HAS_GOURAUD", "CLR_HAS_FLAT"})});

  c.push_back({"ScreenLinear",
               [] {
                 Scene s = base_scene();
                 s.render.perspective_correct = false;
                 return s;
               },
               "", passes_with({}, {}), buffers_with(),
               expected_programs(kPoint, {"CLR_SCREEN_LINEAR", "CLR_HAS_PHONG"})});

  c.push_back({"Samples4DoublesTheSampleGrid",
               [] {
                 Scene s = base_scene();
                 s.render.samples = 4;
                 return s;
               },
               "", passes_with({}, {}, {}, "output (box filter 4 samples)"), buffers_with(),
               expected_programs(kPoint, kPhong), 1});

  c.push_back({"Samples16QuadruplesTheSampleGrid",
               [] {
                 Scene s = base_scene();
                 s.render.samples = 16;
                 return s;
               },
               "", passes_with({}, {}, {}, "output (box filter 16 samples)"), buffers_with(),
               expected_programs(kPoint, kPhong), 2});

  c.push_back({"ShadowMapOnASpot",
               [] {
                 Scene s = base_scene();
                 s.lights[1] = spot_light({0, 4, 0}, {0, -1, 0}, 30, 8.0f);
                 s.lights[1].shadow.method = ShadowMethod::map;
                 s.lights[1].shadow.resolution = 500; // rounded up to a multiple of 16
                 return s;
               },
               "",
               passes_with({"shadow map 1 x 512^2 for light 1 (depth-only vertex, setup, bin, raster)"}, {}),
               buffers_with({"shadow_maps"}),
               expected_programs({"CLR_HAS_SPOT"},
                                 {"CLR_HAS_SHADOWS", "CLR_SHADOW_SLOTS=1", "CLR_HAS_SHADOW_MAP", "CLR_HAS_PHONG"}),
               0,
               {{"shadow_maps", 512ull * 512 * 4}}});

  c.push_back(
      {"ShadowMapPcfOnAPointLightIsACube",
       [] {
         Scene s = base_scene();
         s.lights[1].shadow.method = ShadowMethod::map;
         s.lights[1].shadow.resolution = 256;
         s.lights[1].shadow.pcf = 3;
         return s;
       },
       "",
       passes_with({"shadow map 6 x 256^2 for light 1 (depth-only vertex, setup, bin, raster)"}, {}),
       buffers_with({"shadow_maps"}),
       expected_programs(kPoint, {"CLR_HAS_SHADOWS", "CLR_SHADOW_SLOTS=1", "CLR_HAS_SHADOW_MAP", "CLR_HAS_PHONG"}),
       0,
       {{"shadow_maps", 6ull * 256 * 256 * 4}}});

  c.push_back(
      {"ShadowVolume",
       [] {
         Scene s = base_scene();
         s.lights[1].shadow.method = ShadowMethod::volume;
         return s;
       },
       "",
       passes_with({"shadow volume for light 1 (extrude, setup, bin, z-fail stencil raster)"}, {}),
       buffers_with({"volume_stencil", "volume_vtx", "volume_tris", "volume_adjacency"}),
       expected_programs(kPoint, {"CLR_HAS_SHADOWS", "CLR_SHADOW_SLOTS=1", "CLR_HAS_SHADOW_VOLUME", "CLR_HAS_PHONG"}),
       0,
       {{"volume_stencil", kSamples * 4}}});

  c.push_back(
      {"PlanarShadow",
       [] {
         Scene s = base_scene();
         s.lights[1].shadow.method = ShadowMethod::planar;
         s.lights[1].shadow.plane = {0, 1, 0, 0};
         return s;
       },
       "",
       passes_with({"planar shadow for light 1 on 1 receiver object(s) (project, setup, bin, mask raster)"}, {}),
       buffers_with({"planar_mask", "planar_vtx", "planar_tris"}),
       expected_programs(kPoint, {"CLR_HAS_SHADOWS", "CLR_SHADOW_SLOTS=1", "CLR_HAS_PLANAR_SHADOW", "CLR_HAS_PHONG"}),
       0,
       {{"planar_mask", kSamples * 4}}});

  c.push_back(
      {"EveryShadowMethodWithGouraudCarriesColourSets",
       [] {
         Scene s = base_scene();
         s.objects[1].shading = Shading::gouraud;
         s.lights[1].shadow.method = ShadowMethod::volume;
         s.lights.push_back(directional_light({-1, -2, -1}, 0.5f));
         s.lights.back().shadow.method = ShadowMethod::planar;
         s.lights.push_back(spot_light({0, 4, 0}, {0, -1, 0}, 30, 5.0f));
         s.lights.back().shadow.method = ShadowMethod::map;
         s.lights.back().shadow.resolution = 128;
         s.lights.push_back(point_light({-2, 3, 1}, 3.0f)); // unshadowed: colour set 0
         return s;
       },
       "",
       passes_with({"shadow volume for light 1 (extrude, setup, bin, z-fail stencil raster)",
                    "planar shadow for light 2 on 1 receiver object(s) (project, setup, bin, mask raster)",
                    "shadow map 1 x 128^2 for light 3 (depth-only vertex, setup, bin, raster)"},
                   {"vertex_light"}),
       buffers_with({"shadow_maps", "volume_stencil", "volume_vtx", "volume_tris", "volume_adjacency", "planar_mask",
                     "planar_vtx", "planar_tris"},
                    {"vtx_colors"}),
       expected_programs({"CLR_HAS_POINT", "CLR_HAS_SPOT", "CLR_HAS_DIRECTIONAL"},
                         {"CLR_HAS_SHADOWS", "CLR_SHADOW_SLOTS=3", "CLR_HAS_SHADOW_MAP", "CLR_HAS_PLANAR_SHADOW",
                          "CLR_HAS_SHADOW_VOLUME", "CLR_HAS_PHONG", "CLR_HAS_GOURAUD", "CLR_COLOR_SETS=4"}),
       0,
       {{"shadow_maps", 128ull * 128 * 4}, {"volume_stencil", kSamples * 4}, {"planar_mask", kSamples * 4}}});

  c.push_back(
      {"AreaLightShadowMapHasASlotPerSample",
       [] {
         Scene s = base_scene();
         s.lights[1].area = AreaLight{{1, 1}, 4};
         s.lights[1].direction = {0, -1, 0};
         s.lights[1].shadow.method = ShadowMethod::map;
         s.lights[1].shadow.resolution = 64;
         return s;
       },
       "",
       passes_with({"shadow map 6 x 64^2 for light 1 sample 0 (depth-only vertex, setup, bin, raster)",
                    "shadow map 6 x 64^2 for light 1 sample 1 (depth-only vertex, setup, bin, raster)",
                    "shadow map 6 x 64^2 for light 1 sample 2 (depth-only vertex, setup, bin, raster)",
                    "shadow map 6 x 64^2 for light 1 sample 3 (depth-only vertex, setup, bin, raster)"},
                   {}),
       buffers_with({"shadow_maps"}),
       expected_programs(kPoint, {"CLR_HAS_SHADOWS", "CLR_SHADOW_SLOTS=4", "CLR_HAS_SHADOW_MAP", "CLR_HAS_PHONG"}),
       0,
       {{"shadow_maps", 4ull * 6 * 64 * 64 * 4}}});

  auto transparent = [](Transparency t, int max_layers = 16) {
    return [t, max_layers] {
      Scene s = base_scene();
      s.render.transparency = t;
      s.render.max_layers = max_layers;
      add_object(s, make_sphere(0.4, 12, 6), add_material(s, glass(0.5f)),
                 glm::translate(glm::dmat4(1.0), {0.8, 0.5, 1}));
      return s;
    };
  };
  c.push_back(
      {"TransparencyLinkedList",
       transparent(Transparency::linked_list),
       "",
       passes_with({}, {"transparent view: setup, bin, insert into per-pixel lists"}, {"resolve (max_layers 16)"}),
       buffers_with({"oit_heads", "oit_nodes"}),
       expected_programs(kPoint, kPhong, Transparency::linked_list),
       0,
       {{"oit_heads", kSamples * 4}, {"oit_nodes", (kSamples + 1024) * sizeof(clr_OitNode)}}});

  c.push_back(
      {"TransparencyLinkedListMaxLayers5", transparent(Transparency::linked_list, 5), "",
       passes_with({}, {"transparent view: setup, bin, insert into per-pixel lists"}, {"resolve (max_layers 5)"}),
       buffers_with({"oit_heads", "oit_nodes"}), expected_programs(kPoint, kPhong, Transparency::linked_list, 5)});

  c.push_back({"TransparencySorted", transparent(Transparency::sorted), "",
               passes_with({}, {"transparent view: setup, bin, per-tile sort; blend after shading"}), buffers_with(),
               expected_programs(kPoint, kPhong, Transparency::sorted)});

  c.push_back({"TransparencyWeighted",
               transparent(Transparency::weighted),
               "",
               passes_with({}, {"transparent view: setup, bin, weighted accumulate; composite after shading"}),
               buffers_with({"oit_accum"}),
               expected_programs(kPoint, kPhong, Transparency::weighted),
               0,
               {{"oit_accum", kSamples * 5 * 8}}});

  c.push_back({"TransparencyMethodNone", transparent(Transparency::none), "", passes_with({}, {}), buffers_with(),
               expected_programs(kPoint, kPhong)});

  c.push_back({"AovNormalTurnsTransparencyOff", transparent(Transparency::linked_list), "normal", passes_with({}, {}),
               buffers_with(), expected_programs({}, {"CLR_AOV=" + std::to_string(CLR_AOV_NORMAL)})});

  c.push_back({"AovNormalOnAShadowedGouraudSceneHasNoLightingOrShadowPass",
               [] {
                 Scene s = base_scene();
                 s.objects[1].shading = Shading::gouraud;
                 s.objects[0].shading = Shading::flat;
                 s.lights[1].shadow.method = ShadowMethod::map;
                 s.lights.push_back(directional_light({-1, -2, -1}, 0.5f));
                 s.lights.back().shadow.method = ShadowMethod::volume;
                 return s;
               },
               "normal", passes_with({}, {}), buffers_with(),
               expected_programs({}, {"CLR_AOV=" + std::to_string(CLR_AOV_NORMAL)})});

  c.push_back(
      {"AovShadowKeepsTheShadowPasses",
       [] {
         Scene s = base_scene();
         s.lights[1].shadow.method = ShadowMethod::planar;
         s.lights[1].shadow.plane = {0, 1, 0, 0};
         return s;
       },
       "shadow",
       passes_with({"planar shadow for light 1 on 1 receiver object(s) (project, setup, bin, mask raster)"}, {}),
       buffers_with({"planar_mask", "planar_vtx", "planar_tris"}),
       expected_programs(kPoint, {"CLR_HAS_SHADOWS", "CLR_SHADOW_SLOTS=1", "CLR_HAS_PLANAR_SHADOW",
                                  "CLR_AOV=" + std::to_string(CLR_AOV_SHADOW), "CLR_HAS_PHONG"})});

  c.push_back({"AovTriangleIdUsesOneSample",
               [] {
                 Scene s = base_scene();
                 s.render.samples = 16;
                 return s;
               },
               "triangle-id", passes_with({}, {}), buffers_with(),
               expected_programs({}, {"CLR_AOV=" + std::to_string(CLR_AOV_TRIANGLE_ID)})});

  c.push_back({"AovDepthKeepsTheSampleGrid",
               [] {
                 Scene s = base_scene();
                 s.render.samples = 4;
                 return s;
               },
               "depth", passes_with({}, {}, {}, "output (box filter 4 samples)"), buffers_with(),
               expected_programs({}, {"CLR_AOV=" + std::to_string(CLR_AOV_DEPTH)}), 1});

  return c;
}

void PrintTo(const PlanCase& c, std::ostream* os) {
  *os << c.name;
}

Strings sorted(Strings v) {
  std::sort(v.begin(), v.end());
  return v;
}

class FeaturePlanTable : public ::testing::TestWithParam<PlanCase> {};

TEST_P(FeaturePlanTable, PassesBuffersAndDefinesAreExactlyTheExpectedOnes) {
  const PlanCase& c = GetParam();
  Scene scene = c.scene();
  FeaturePlan plan = make_feature_plan(scene, PlanOptions{c.aov});
  SCOPED_TRACE(plan.describe());

  Strings passes;
  for (const PlannedPass& p : plan.passes)
    passes.push_back(p.name);
  EXPECT_EQ(passes, c.passes);

  Strings buffers;
  std::map<std::string, std::uint64_t> bytes;
  for (const PlannedBuffer& b : plan.buffers) {
    buffers.push_back(b.name);
    bytes[b.name] = b.bytes;
    EXPECT_GT(b.bytes, 0u) << b.name;
  }
  EXPECT_EQ(buffers, c.buffers);

  std::map<std::string, Strings> programs;
  for (const PlannedProgram& p : plan.programs) {
    std::string key = p.variant.empty() ? p.file : p.file + " [" + p.variant + "]";
    EXPECT_EQ(programs.count(key), 0u) << "program planned twice: " << key;
    programs[key] = sorted(p.defines);
  }
  std::map<std::string, Strings> expected;
  for (const auto& [file, defines] : c.programs)
    expected[file] = sorted(defines);
  EXPECT_EQ(programs, expected);

  // The sample grid and the per-sample buffers follow the samples per pixel.
  EXPECT_EQ(plan.samples_log2, c.samples_log2);
  EXPECT_EQ(plan.sample_width, std::uint32_t(kW) << c.samples_log2);
  EXPECT_EQ(plan.sample_height, std::uint32_t(kH) << c.samples_log2);
  std::uint64_t samples = std::uint64_t(plan.sample_width) * plan.sample_height;
  EXPECT_EQ(bytes["vis"], samples * sizeof(std::uint64_t));
  EXPECT_EQ(bytes["color"], samples * 3 * sizeof(float));
  for (const auto& [name, size] : c.sizes)
    EXPECT_EQ(bytes[name], size) << name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, FeaturePlanTable, ::testing::ValuesIn(plan_cases()),
                         [](const ::testing::TestParamInfo<PlanCase>& i) { return i.param.name; });

// The plan's summary flags agree with the defines (what the renderer's passes read).
TEST(FeaturePlan, FlagsMatchTheScene) {
  Scene s = base_scene();
  s.lights[1].shadow.method = ShadowMethod::volume;
  s.lights.push_back(directional_light({0, -1, 0}, 1.0f));
  s.lights.back().shadow.method = ShadowMethod::planar;
  s.objects[0].shading = Shading::flat;
  FeaturePlan p = make_feature_plan(s);
  EXPECT_TRUE(p.point);
  EXPECT_FALSE(p.spot);
  EXPECT_TRUE(p.directional);
  EXPECT_FALSE(p.specular);
  EXPECT_FALSE(p.attenuation);
  EXPECT_TRUE(p.phong);
  EXPECT_FALSE(p.gouraud);
  EXPECT_TRUE(p.flat);
  EXPECT_EQ(p.shadow_slots, 2);
  EXPECT_EQ(p.shadow_volumes, 1);
  EXPECT_EQ(p.planar_shadows, 1);
  EXPECT_FALSE(p.shadow_maps);
  EXPECT_EQ(p.color_sets, 3);
  EXPECT_EQ(p.transparency, Transparency::none);
  EXPECT_EQ(p.shadows.map_texels, 0u);
}

TEST(FeaturePlan, ProgramLookupNamesTheMissingFile) {
  FeaturePlan p = make_feature_plan(base_scene());
  EXPECT_EQ(p.program("shade.cl").file, "shade.cl");
  EXPECT_THROW(p.program("oit_insert.cl"), std::logic_error);
}

TEST(FeaturePlan, UnknownAovIsRejected) {
  EXPECT_THROW(make_feature_plan(base_scene(), PlanOptions{"colour"}), std::runtime_error);
}

// A textured scene's programs carry the code of its materials' filters and
// wrap modes only (CLR_TEX_FILTERS, CLR_TEX_WRAPS: bits 1 << CLR_FILTER_* and
// 1 << CLR_WRAP_*); an untextured one none of the texture defines.
TEST(FeaturePlan, TexturedProgramsCompileOnlyTheFiltersAndWrapModesTheMaterialsUse) {
  auto shade_defines = [](const Scene& s) {
    for (const PlannedProgram& p : make_feature_plan(s).programs)
      if (p.file == "shade.cl")
        return p.defines;
    ADD_FAILURE() << "no shade.cl planned";
    return Strings{};
  };
  auto texture_defines = [&](const Scene& s) {
    Strings d;
    for (const std::string& x : shade_defines(s))
      if (x.rfind("CLR_TEX", 0) == 0 || x == "CLR_HAS_TEXTURES")
        d.push_back(x);
    return sorted(d);
  };
  Scene s = base_scene();
  EXPECT_EQ(texture_defines(s), Strings{});
  auto image = std::make_shared<TextureImage>();
  image->levels.push_back({1, 1, {glm::vec4(0.5f)}});
  Material& floor = s.materials.at(std::size_t(s.objects[0].material_override));
  floor.maps.kd = image; // the scene's filter (trilinear), repeat
  EXPECT_EQ(texture_defines(s), sorted({"CLR_HAS_TEXTURES", "CLR_TEX_FILTERS=4", "CLR_TEX_WRAPS=1"}));
  Material nearest = matte();
  nearest.maps.ks = image;
  nearest.maps.filter = TextureFilter::nearest;
  nearest.maps.wrap = TextureWrap::mirror;
  const int m = add_material(s, nearest);
  EXPECT_EQ(texture_defines(s), sorted({"CLR_HAS_TEXTURES", "CLR_TEX_FILTERS=4", "CLR_TEX_WRAPS=1"}))
      << "a material no object draws adds nothing";
  s.objects[1].material_override = m;
  EXPECT_EQ(texture_defines(s), sorted({"CLR_HAS_TEXTURES", "CLR_TEX_FILTERS=5", "CLR_TEX_WRAPS=5"}));
  s.render.texture_filter = TextureFilter::anisotropic;
  s.materials.at(std::size_t(s.objects[0].material_override)).maps.wrap = TextureWrap::clamp;
  EXPECT_EQ(texture_defines(s), sorted({"CLR_HAS_TEXTURES", "CLR_TEX_FILTERS=9", "CLR_TEX_WRAPS=6"}));
}

// The lane width: 8 and 16 as asked, 0 the measured default (16), any other
// width an error naming it (the CLI's --lanes only offers 8 and 16).
TEST(FeaturePlan, LaneWidthIsEightOrSixteen) {
  EXPECT_EQ(kernel_lanes(0), 16u);
  EXPECT_EQ(kernel_lanes(8), 8u);
  EXPECT_EQ(kernel_lanes(16), 16u);
  for (std::uint32_t bad : {1u, 4u, 12u, 32u}) {
    try {
      kernel_lanes(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("lanes must be 8 or 16 (got " + std::to_string(bad) + ")"),
                std::string::npos)
          << e.what();
    }
  }
}

} // namespace
} // namespace clr::test
