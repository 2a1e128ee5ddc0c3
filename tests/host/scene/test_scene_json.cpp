// Scene JSON loading: every default of the contract, the values of a full
// scene, transforms, material resolution (scene, MTL, default), mesh sharing,
// relative paths, overrides and warnings.
#include "scene/scene_load.hpp"

#include "scene_test_util.hpp"

#include <cmath>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace clr {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::error_of;
using test::load_json;
using test::minimal_scene;
using test::write_file;
using ::testing::HasSubstr;

void expect_vec(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(SceneJson, MinimalSceneDefaults) {
  const Scene s = load_json(minimal_scene());
  EXPECT_EQ(s.path, "test.json");
  EXPECT_EQ(s.image.width, 64);
  EXPECT_EQ(s.image.height, 48);
  EXPECT_EQ(s.image.background, glm::vec3(0.0f));
  EXPECT_EQ(s.camera.up, glm::dvec3(0, 1, 0));
  EXPECT_EQ(s.camera.projection, Projection::perspective);
  EXPECT_EQ(s.camera.fov_y_deg, 45.0);
  EXPECT_EQ(s.camera.near, 0.1);
  EXPECT_EQ(s.camera.far, 100.0);
  EXPECT_EQ(s.render.reflection, Reflection::phong);
  EXPECT_EQ(s.render.transparency, Transparency::linked_list);
  EXPECT_EQ(s.render.max_layers, 16);
  EXPECT_EQ(s.render.samples, 1);
  EXPECT_TRUE(s.render.perspective_correct);
  EXPECT_TRUE(s.lights.empty());
  EXPECT_TRUE(s.objects.empty());
  ASSERT_EQ(s.materials.size(), 1u); // only the default material
  EXPECT_EQ(s.materials[0].name, "(default)");
  EXPECT_TRUE(s.warnings.empty());
}

TEST(SceneJson, DefaultMaterialFollowsTheContract) {
  const Material m = load_json(minimal_scene()).materials.back();
  EXPECT_EQ(m.kd, glm::vec3(0.8f));
  EXPECT_EQ(m.ka, glm::vec3(0.8f));
  EXPECT_EQ(m.ks, glm::vec3(0.0f));
  EXPECT_EQ(m.ke, glm::vec3(0.0f));
  EXPECT_EQ(m.ns, 32.0f);
  EXPECT_EQ(m.alpha, 1.0f);
}

TEST(SceneJson, MaterialValuesAndDefaults) {
  json doc = minimal_scene();
  doc["materials"] = json::parse(R"({
    "red":   { "ka": 0.2, "kd": [0.8, 0.1, 0.1], "ks": 0.5, "ns": 64 },
    "plain": { "kd": [0.2, 0.3, 0.9] },
    "empty": {},
    "glass": { "alpha": 0.35, "ke": [1, 0.9, 0.6] },
    "x_note": "extension keys are not materials"
  })");
  const Scene s = load_json(doc);
  ASSERT_EQ(s.materials.size(), 5u); // sorted by name, then the default
  const auto find = [&](const std::string& n) {
    for (const Material& m : s.materials)
      if (m.name == n)
        return m;
    ADD_FAILURE() << "no material " << n;
    return Material{};
  };
  const Material red = find("red");
  EXPECT_EQ(red.ka, glm::vec3(0.2f));
  EXPECT_EQ(red.kd, glm::vec3(0.8f, 0.1f, 0.1f));
  EXPECT_EQ(red.ks, glm::vec3(0.5f));
  EXPECT_EQ(red.ns, 64.0f);
  EXPECT_EQ(red.alpha, 1.0f);
  EXPECT_EQ(find("plain").ka, glm::vec3(0.2f, 0.3f, 0.9f)); // ka defaults to kd
  EXPECT_EQ(find("empty").kd, glm::vec3(0.8f));
  EXPECT_EQ(find("empty").ka, glm::vec3(0.8f));
  EXPECT_EQ(find("glass").alpha, 0.35f);
  EXPECT_EQ(find("glass").ke, glm::vec3(1, 0.9f, 0.6f));
  EXPECT_EQ(s.materials.back().name, "(default)");
}

TEST(SceneJson, LightsWithDefaults) {
  json doc = minimal_scene();
  doc["lights"] = json::parse(R"([
    { "type": "ambient", "color": 0.15 },
    { "type": "point", "position": [2, 4, 2], "intensity": 20, "shadow": { "method": "map" } },
    { "type": "directional", "direction": [0, -2, 0], "color": [1, 0.95, 0.9] },
    { "type": "spot", "position": [0, 5, 0], "direction": [3, 0, 4], "cutoff": 25,
      "shadow": { "method": "planar", "plane": [0, 2, 0, 4] } },
    { "type": "point", "position": [0, 0, 0], "attenuation": [1, 0.5, 0],
      "shadow": { "method": "map", "resolution": 512, "bias": 0.01, "pcf": 3 },
      "area": { "size": [1, 2] } },
    { "type": "spot", "position": [0, 0, 0], "direction": [0, 0, -1], "cutoff": 90, "exponent": 16,
      "shadow": { "method": "volume", "area": { "size": [0.5, 0.5], "samples": 64 } } }
  ])");
  const Scene s = load_json(doc);
  ASSERT_EQ(s.lights.size(), 6u);
  const Light& ambient = s.lights[0];
  EXPECT_EQ(ambient.type, LightType::ambient);
  EXPECT_EQ(ambient.rgb_intensity(), glm::vec3(0.15f));
  const Light& point = s.lights[1];
  EXPECT_EQ(point.color, glm::vec3(1.0f));
  EXPECT_EQ(point.intensity, 20.0f);
  EXPECT_EQ(point.position, glm::dvec3(2, 4, 2));
  EXPECT_EQ(point.attenuation, glm::dvec3(0, 0, 1));
  EXPECT_EQ(point.shadow.method, ShadowMethod::map);
  EXPECT_EQ(point.shadow.resolution, 2048);
  EXPECT_EQ(point.shadow.pcf, 1);
  EXPECT_FALSE(point.shadow.bias.has_value());
  EXPECT_FALSE(point.area.has_value());
  const Light& dir = s.lights[2];
  EXPECT_EQ(dir.intensity, 1.0f);
  EXPECT_EQ(dir.direction, glm::dvec3(0, -1, 0)); // normalised
  EXPECT_EQ(dir.shadow.method, ShadowMethod::none);
  const Light& spot = s.lights[3];
  EXPECT_EQ(spot.cutoff_deg, 25.0);
  EXPECT_EQ(spot.exponent, 0.0);
  expect_vec(spot.direction, {0.6, 0, 0.8});
  EXPECT_EQ(spot.shadow.method, ShadowMethod::planar);
  EXPECT_EQ(spot.shadow.plane, glm::dvec4(0, 1, 0, 2)); // normalised
  const Light& tuned = s.lights[4];
  EXPECT_EQ(tuned.attenuation, glm::dvec3(1, 0.5, 0));
  EXPECT_EQ(tuned.shadow.resolution, 512);
  EXPECT_EQ(tuned.shadow.bias, 0.01);
  EXPECT_EQ(tuned.shadow.pcf, 3);
  ASSERT_TRUE(tuned.area.has_value());
  EXPECT_EQ(tuned.area->size, glm::dvec2(1, 2));
  EXPECT_EQ(tuned.area->samples, 16);
  const Light& soft = s.lights[5];
  EXPECT_EQ(soft.exponent, 16.0);
  EXPECT_EQ(soft.cutoff_deg, 90.0);
  ASSERT_TRUE(soft.area.has_value()); // "area" accepted inside "shadow" too
  EXPECT_EQ(soft.area->samples, 64);
}

TEST(SceneJson, CameraValuesAndOrthographic) {
  json doc = minimal_scene();
  doc["camera"] = json::parse(R"({ "eye": [0, 2, 6], "target": [0, 0.5, 0], "up": [0, 2, 0],
                                   "fov_y": 60, "near": 0.5, "far": 40 })");
  Scene s = load_json(doc);
  EXPECT_EQ(s.camera.eye, glm::dvec3(0, 2, 6));
  EXPECT_EQ(s.camera.target, glm::dvec3(0, 0.5, 0));
  EXPECT_EQ(s.camera.up, glm::dvec3(0, 2, 0));
  EXPECT_EQ(s.camera.fov_y_deg, 60.0);
  EXPECT_EQ(s.camera.near, 0.5);
  EXPECT_EQ(s.camera.far, 40.0);
  doc["camera"]["projection"] = "orthographic";
  doc["camera"]["height"] = 3.5;
  s = load_json(doc);
  EXPECT_EQ(s.camera.projection, Projection::orthographic);
  EXPECT_EQ(s.camera.ortho_height, 3.5);
}

TEST(SceneJson, RenderValues) {
  json doc = minimal_scene();
  doc["render"] = json::parse(
      R"({ "reflection": "blinn-phong", "transparency": { "method": "sorted", "max_layers": 4 },
                                   "samples": 16, "perspective_correct": false })");
  doc["image"]["background"] = json::array({0.02, 0.5, 1});
  const Scene s = load_json(doc);
  EXPECT_EQ(s.render.reflection, Reflection::blinn_phong);
  EXPECT_EQ(s.render.transparency, Transparency::sorted);
  EXPECT_EQ(s.render.max_layers, 4);
  EXPECT_EQ(s.render.samples, 16);
  EXPECT_FALSE(s.render.perspective_correct);
  EXPECT_EQ(s.image.background, glm::vec3(0.02f, 0.5f, 1.0f));
  for (const char* m : {"linked-list", "weighted", "none"}) {
    doc["render"]["transparency"]["method"] = m;
    EXPECT_NO_THROW(load_json(doc)) << m;
  }
}

TEST(SceneJson, ObjectDefaultsOpaqueAndTransparent) {
  json doc = minimal_scene();
  doc["materials"] = json::parse(R"({ "solid": {}, "glass": { "alpha": 0.5 } })");
  doc["objects"] = json::parse(R"([
    { "primitive": "sphere" },
    { "primitive": "cube", "material": "glass" },
    { "primitive": "cube", "material": "glass", "cull": "back", "casts_shadows": true, "shading": "flat" },
    { "primitive": "plane", "material": "solid", "cull": "none", "casts_shadows": false, "shading": "gouraud" }
  ])");
  const Scene s = load_json(doc);
  ASSERT_EQ(s.objects.size(), 4u);
  const Object& plain = s.objects[0];
  EXPECT_EQ(plain.shading, Shading::phong);
  EXPECT_EQ(plain.cull, Cull::back);
  EXPECT_TRUE(plain.casts_shadows);
  EXPECT_FALSE(plain.transparent);
  EXPECT_EQ(plain.model, glm::dmat4(1.0));
  const std::uint32_t default_index = static_cast<std::uint32_t>(s.materials.size() - 1);
  for (const std::uint32_t m : plain.mesh->tri_material)
    EXPECT_EQ(m, default_index);
  const Object& glass = s.objects[1];
  EXPECT_TRUE(glass.transparent);
  EXPECT_EQ(glass.cull, Cull::none);
  EXPECT_FALSE(glass.casts_shadows);
  EXPECT_EQ(s.materials[glass.material_of(0)].name, "glass");
  EXPECT_EQ(glass.material_override, 0); // materials sorted: glass, solid, (default)
  EXPECT_EQ(plain.material_override, -1);
  EXPECT_EQ(s.objects[1].mesh, s.objects[2].mesh); // same cube, shared
  EXPECT_EQ(s.objects[2].cull, Cull::back);
  EXPECT_TRUE(s.objects[2].casts_shadows);
  EXPECT_EQ(s.objects[2].shading, Shading::flat);
  EXPECT_EQ(s.objects[3].cull, Cull::none);
  EXPECT_FALSE(s.objects[3].casts_shadows);
  EXPECT_EQ(s.objects[3].shading, Shading::gouraud);
}

TEST(SceneJson, PrimitiveDefaultsFillTheUnitCube) {
  json doc = minimal_scene();
  for (const char* p : {"plane", "cube", "sphere", "torus", "cylinder"})
    doc["objects"].push_back({{"primitive", p}});
  const Scene s = load_json(doc);
  const std::size_t expected_triangles[] = {2, 12, 2 * 32 * 15, 2 * 48 * 16, 4 * 32};
  for (std::size_t i = 0; i < 5; ++i) {
    const Mesh& m = *s.objects[i].mesh;
    EXPECT_EQ(m.triangles.size(), expected_triangles[i]) << m.source;
    glm::vec3 hi(0.0f);
    for (const glm::vec3& p : m.positions)
      hi = glm::max(hi, glm::abs(p));
    EXPECT_NEAR(std::max({hi.x, hi.y, hi.z}), 1.0f, 1e-6f) << m.source;
  }
}

TEST(SceneJson, PrimitiveParameters) {
  json doc = minimal_scene();
  doc["objects"] = json::parse(R"([
    { "primitive": "plane", "size": [20, 10] },
    { "primitive": "cube", "size": [1, 2, 3] },
    { "primitive": "sphere", "radius": 0.5, "segments": 8, "rings": 4 },
    { "primitive": "torus", "radius": 2, "tube": 0.5, "segments": 5, "rings": 3 },
    { "primitive": "cylinder", "radius": 3, "height": 1, "segments": 7 },
    { "primitive": "cube", "size": 4, "normals": "angle" },
    { "primitive": "plane", "size": 3 }
  ])");
  const Scene s = load_json(doc);
  EXPECT_EQ(s.objects[0].mesh->positions[0], glm::vec3(-10, 0, -5));
  EXPECT_EQ(std::abs(s.objects[1].mesh->positions[0].z), 1.5f);
  EXPECT_EQ(s.objects[2].mesh->triangles.size(), 2u * 8 * 3);
  EXPECT_EQ(s.objects[3].mesh->positions.size(), 15u);
  EXPECT_EQ(s.objects[4].mesh->triangles.size(), 28u);
  EXPECT_EQ(s.objects[5].mesh->positions.size(), 8u); // welded for recomputed normals
  EXPECT_EQ(std::abs(s.objects[6].mesh->positions[0].x), 1.5f);
}

TEST(SceneJson, TransformOrderScaleRotateTranslate) {
  json doc = minimal_scene();
  doc["objects"] = json::parse(R"([
    { "primitive": "cube", "transform": { "translate": [1, 0, 0], "rotate": [0, 2, 0, 90], "scale": 2 } },
    { "primitive": "cube", "transform": { "scale": [1, 2, 3] } },
    { "primitive": "cube", "transform": { "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 7,8,9,1] } },
    { "primitive": "cube", "transform": { "matrix": [2,0,0,0, 0,0,1,0, 0,-1,0,0, 0,0,0,1] } }
  ])");
  const Scene s = load_json(doc);
  // (1,0,0): scale -> (2,0,0), rotate 90 deg about +y -> (0,0,-2), translate -> (1,0,-2).
  expect_vec(glm::dvec3(s.objects[0].model * glm::dvec4(1, 0, 0, 1)), {1, 0, -2});
  expect_vec(glm::dvec3(s.objects[1].model * glm::dvec4(1, 1, 1, 1)), {1, 2, 3});
  expect_vec(glm::dvec3(s.objects[2].model * glm::dvec4(0, 0, 0, 1)), {7, 8, 9}); // column-major
  expect_vec(glm::dvec3(s.objects[3].model * glm::dvec4(0, 1, 0, 1)), {0, 0, 1});
}

TEST(SceneJson, ExtensionKeysAreAcceptedEverywhere) {
  json doc = minimal_scene();
  doc["x_comment"] = "anything";
  doc["image"]["x_dpi"] = 300;
  doc["camera"]["x_rig"] = {{"a", 1}};
  doc["materials"] = {{"m", {{"x_source", "paint"}}}};
  doc["lights"] = json::parse(R"([{ "type": "point", "position": [0, 1, 0], "x_name": "key",
                                   "shadow": { "method": "map", "x_cascade": 2 } }])");
  doc["objects"] = json::parse(R"([{ "primitive": "sphere", "x_id": 7, "transform": { "x_note": 1 } }])");
  doc["render"] = {{"x_tonemap", "aces"}, {"transparency", {{"x_k", 1}}}};
  EXPECT_NO_THROW(load_json(doc));
}

// ---------------------------------------------------------------- meshes from files

struct MeshScene {
  fs::path dir = test::test_scratch();
  MeshScene() {
    write_file(dir / "models/quad.obj",
               std::string("mtllib quad.mtl\n") + test::small_obj() + "usemtl blue\nf 1 3 4\nusemtl glassy\nf 1 2 4\n");
    write_file(dir / "models/quad.mtl", "newmtl blue\nKd 0 0 1\nnewmtl glassy\nd 0.5\n");
    write_file(dir / "models/plain.obj", test::small_obj());
  }
};

TEST(SceneJson, MtlMaterialsFollowSceneMaterials) {
  MeshScene f;
  json doc = minimal_scene();
  doc["materials"] = {{"red", {{"kd", {1, 0, 0}}}}};
  doc["objects"] = json::parse(R"([{ "mesh": "models/quad.obj" }, { "mesh": "models/plain.obj" }])");
  const Scene s = load_json(doc, f.dir);
  ASSERT_EQ(s.materials.size(), 4u);
  EXPECT_EQ(s.materials[0].name, "red");
  const std::string label = (f.dir / "models/quad.obj").generic_string();
  EXPECT_EQ(s.materials[1].name, label + ":blue");
  EXPECT_EQ(s.materials[2].name, label + ":glassy");
  EXPECT_EQ(s.materials[3].name, "(default)");
  EXPECT_EQ(s.objects[0].mesh->tri_material, (std::vector<std::uint32_t>{3, 3, 1, 2}));
  EXPECT_TRUE(s.objects[0].transparent); // one of its materials has alpha < 1
  EXPECT_EQ(s.objects[0].cull, Cull::none);
  EXPECT_EQ(s.objects[1].mesh->tri_material, (std::vector<std::uint32_t>{3, 3}));
  EXPECT_FALSE(s.objects[1].transparent);
}

TEST(SceneJson, SceneMaterialOverridesMtl) {
  MeshScene f;
  json doc = minimal_scene();
  doc["materials"] = {{"red", {{"kd", {1, 0, 0}}}}};
  doc["objects"] = json::parse(R"([{ "mesh": "models/quad.obj", "material": "red" }, { "mesh": "models/quad.obj" }])");
  const Scene s = load_json(doc, f.dir);
  const Object &red = s.objects[0], &mtl = s.objects[1];
  EXPECT_EQ(red.material_override, 0);
  for (std::size_t t = 0; t < red.mesh->triangles.size(); ++t)
    EXPECT_EQ(red.material_of(t), 0u);
  EXPECT_FALSE(red.transparent); // only red counts, not the MTL's glassy
  EXPECT_EQ(red.cull, Cull::back);
  EXPECT_EQ(mtl.material_override, -1);
  EXPECT_EQ(mtl.material_of(3), 2u);
  EXPECT_TRUE(mtl.transparent);
  EXPECT_EQ(red.mesh, mtl.mesh); // the override does not copy the mesh
  EXPECT_EQ(red.mesh->tri_material, (std::vector<std::uint32_t>{3, 3, 1, 2}));
  EXPECT_EQ(s.materials.size(), 4u); // the MTL is loaded once
}

TEST(SceneJson, MeshesAreSharedPerPathAndNormals) {
  MeshScene f;
  json doc = minimal_scene();
  doc["objects"] = json::parse(R"([
    { "mesh": "models/plain.obj" },
    { "mesh": "models/../models/plain.obj", "transform": { "translate": [1, 0, 0] } },
    { "mesh": "models/plain.obj", "normals": "angle" },
    { "primitive": "sphere" }, { "primitive": "sphere" }, { "primitive": "sphere", "radius": 2 },
    { "mesh": "models/plain.obj", "material": "m" }
  ])");
  doc["materials"] = {{"m", json::object()}};
  const Scene s = load_json(doc, f.dir);
  EXPECT_EQ(s.objects[0].mesh, s.objects[1].mesh);
  EXPECT_NE(s.objects[0].mesh, s.objects[2].mesh);
  EXPECT_EQ(s.objects[3].mesh, s.objects[4].mesh);
  EXPECT_NE(s.objects[3].mesh, s.objects[5].mesh);
  EXPECT_EQ(s.objects[0].mesh, s.objects[6].mesh);
}

TEST(SceneJson, RelativeMeshPathsResolveAgainstTheSceneFile) {
  MeshScene f;
  json doc = minimal_scene();
  doc["objects"] = json::parse(R"([{ "mesh": "../models/plain.obj" }])");
  write_file(f.dir / "scenes/a.json", doc.dump());
  const Scene s = load_scene_file(f.dir / "scenes/a.json");
  EXPECT_EQ(s.objects[0].mesh->triangles.size(), 2u);
  EXPECT_EQ(s.objects[0].mesh->source, (f.dir / "models/plain.obj").generic_string());
  EXPECT_EQ(s.path, (f.dir / "scenes/a.json").generic_string());
}

TEST(SceneJson, UnknownUsemtlIsAWarning) {
  MeshScene f;
  write_file(f.dir / "models/box.obj", std::string(test::small_obj()) + "usemtl Default\nf 1 2 3\n");
  json doc = minimal_scene();
  doc["objects"] = json::parse(R"([{ "mesh": "models/box.obj" }, { "mesh": "models/box.obj" }])");
  const Scene s = load_json(doc, f.dir);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_THAT(s.warnings[0], HasSubstr("test.json: objects[0].mesh: "));
  EXPECT_THAT(s.warnings[0], HasSubstr("usemtl 'Default'"));
  doc["materials"] = {{"m", json::object()}};
  doc["objects"] = json::parse(R"([{ "mesh": "models/box.obj", "material": "m" }])");
  EXPECT_TRUE(load_json(doc, f.dir).warnings.empty()); // overridden: nothing to warn about
}

TEST(SceneJson, FileNormalsAreUsedByDefault) {
  MeshScene f;
  write_file(f.dir / "models/vn.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 1 0 0\nf 1//1 2//1 3//2\n");
  json doc = minimal_scene();
  doc["objects"] = json::parse(R"([{ "mesh": "models/vn.obj" }, { "mesh": "models/vn.obj", "normals": "mesh" },
                                   { "mesh": "models/vn.obj", "normals": "area" }])");
  const Scene s = load_json(doc, f.dir);
  EXPECT_EQ(s.objects[0].mesh->normals[2], glm::vec3(1, 0, 0));
  EXPECT_EQ(s.objects[1].mesh->normals[2], glm::vec3(1, 0, 0));
  EXPECT_EQ(s.objects[2].mesh->normals[2], glm::vec3(0, 0, 1));
}

// The project's own scenes (scenes/*.json) and the shared benchmark scenes.
void expect_scenes_load(const fs::path& dir) {
  int loaded = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".json")
      continue;
    const Scene s = load_scene_file(entry.path());
    EXPECT_FALSE(s.objects.empty()) << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 1);
}

TEST(SceneJson, ProjectScenesLoad) {
  if (!fs::exists(test::source_dir() / "scenes"))
    GTEST_SKIP() << "no scenes/";
  expect_scenes_load(test::source_dir() / "scenes");
}

TEST(SceneJson, BenchScenesLoad) {
  if (!fs::exists(test::shared_dir() / "bench-scenes") || !fs::exists(test::models_dir()))
    GTEST_SKIP() << "no shared bench scenes";
  expect_scenes_load(test::shared_dir() / "bench-scenes");
}

// The example of shared/docs/scene-format.md, as printed there. It names a
// material "floor" it does not define, which must be reported; with "floor"
// added, it loads with the values it states.
TEST(SceneJson, ContractExample) {
  const fs::path doc_path = test::shared_dir() / "docs/scene-format.md";
  if (!fs::exists(doc_path))
    GTEST_SKIP() << "no shared/docs/scene-format.md";
  std::ifstream in(doc_path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t start = text.find("```json\n");
  ASSERT_NE(start, std::string::npos);
  const std::size_t end = text.find("```", start + 8);
  json doc = json::parse(text.substr(start + 8, end - start - 8));
  const fs::path dir = test::test_scratch();
  write_file(dir / "models/bunny.obj", test::small_obj());
  EXPECT_EQ(error_of([&] { load_json(doc, dir); }),
            "test.json: objects[1].material: unknown material 'floor' (the scene defines 'glass', "
            "'lamp', 'red')");
  doc["materials"]["floor"] = json::object();
  const Scene s = load_json(doc, dir);
  EXPECT_EQ(s.image.width, 1280);
  EXPECT_EQ(s.lights.size(), 4u);
  EXPECT_EQ(s.lights[1].shadow.method, ShadowMethod::map);
  EXPECT_EQ(s.lights[3].shadow.method, ShadowMethod::volume);
  EXPECT_EQ(s.lights[3].exponent, 16.0);
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_TRUE(s.objects[2].transparent); // glass, alpha 0.35
  EXPECT_FALSE(s.objects[2].casts_shadows);
  EXPECT_EQ(s.objects[2].mesh->triangles.size(), 2u * 48 * 23);
  EXPECT_EQ(s.render.max_layers, 16);
}

// ---------------------------------------------------------------- overrides

TEST(SceneJson, OverridesSetValues) {
  json doc = minimal_scene();
  doc["lights"] = json::parse(R"([{ "type": "point", "position": [0, 1, 0] }])");
  apply_override(doc, "render.samples=4", "t.json");
  apply_override(doc, "lights[0].shadow.method=volume", "t.json"); // creates "shadow"
  apply_override(doc, "camera.eye=[1, 2, 3]", "t.json");
  apply_override(doc, "render.transparency.method=sorted", "t.json"); // creates nested objects
  apply_override(doc, " render.perspective_correct =false", "t.json");
  apply_override(doc, "materials[\"my mat\"].kd=0.5", "t.json");
  apply_override(doc, "x_label=hello world", "t.json"); // not JSON: a string
  apply_override(doc, "x_empty=", "t.json");
  EXPECT_EQ(doc["render"]["samples"], 4);
  EXPECT_EQ(doc["lights"][0]["shadow"]["method"], "volume");
  EXPECT_EQ(doc["camera"]["eye"], json::array({1, 2, 3}));
  EXPECT_EQ(doc["render"]["transparency"]["method"], "sorted");
  EXPECT_EQ(doc["render"]["perspective_correct"], false);
  EXPECT_EQ(doc["materials"]["my mat"]["kd"], 0.5);
  EXPECT_EQ(doc["x_label"], "hello world");
  EXPECT_EQ(doc["x_empty"], "");
  const Scene s = load_json(doc);
  EXPECT_EQ(s.render.samples, 4);
  EXPECT_EQ(s.lights[0].shadow.method, ShadowMethod::volume);
  EXPECT_EQ(s.camera.eye, glm::dvec3(1, 2, 3));
  EXPECT_EQ(s.render.transparency, Transparency::sorted);
}

TEST(SceneJson, SwitchingShadowMethodKeepsOtherMethodsKeysValid) {
  json doc = minimal_scene();
  doc["lights"] = json::parse(R"([{ "type": "point", "position": [0, 1, 0],
                                   "shadow": { "method": "map", "resolution": 1024, "pcf": 3 } }])");
  apply_override(doc, "lights[0].shadow.method=volume", "t.json");
  EXPECT_EQ(load_json(doc).lights[0].shadow.method, ShadowMethod::volume);
}

TEST(SceneJson, OverrideErrorsNameTheOverride) {
  json doc = minimal_scene();
  doc["lights"] = json::parse(R"([{ "type": "point", "position": [0, 1, 0] }])");
  const auto err = [&](const std::string& o) { return error_of([&] { apply_override(doc, o, "t.json"); }); };
  EXPECT_EQ(err("render.samples"), "t.json: override 'render.samples': expected path=value (e.g. render.samples=4)");
  EXPECT_THAT(err("render..samples=1"), HasSubstr("t.json: override 'render..samples=1': empty key"));
  EXPECT_THAT(err("render.=1"), HasSubstr("'.' must be followed by a key"));
  EXPECT_THAT(err("=1"), HasSubstr("empty path"));
  EXPECT_THAT(err("lights[x].type=spot"), HasSubstr("array index 'x' is not a non-negative integer"));
  EXPECT_THAT(err("lights[0.type=spot"), HasSubstr("unclosed '['"));
  EXPECT_EQ(err("lights[3].type=spot"),
            "t.json: override 'lights[3].type=spot': lights[3] does not exist (lights has 1 elements)");
  EXPECT_THAT(err("image.width[0]=1"), HasSubstr("image.width is number 64, not an array"));
  EXPECT_THAT(err("format.version=2"), HasSubstr("format is string 'clraster-scene/1', not an object"));
  EXPECT_THAT(err("lights[0]x=1"), HasSubstr("expected '.' or '['"));
  EXPECT_THAT(err("camera.fov_y=1e999"), HasSubstr("override 'camera.fov_y=1e999': value '1e999'"));
}

TEST(SceneJson, OverridesAreValidatedLikeTheFile) {
  const fs::path dir = test::test_scratch();
  write_file(dir / "s.json", minimal_scene().dump());
  const std::string label = (dir / "s.json").generic_string();
  EXPECT_EQ(error_of([&] { load_scene_file(dir / "s.json", {"render.samples=3"}); }),
            label + ": render.samples: 3 is not one of 1, 4, 16");
  EXPECT_EQ(error_of([&] { load_scene_file(dir / "s.json", {"camera.fov_y=NaN"}); }),
            label + ": camera.fov_y: expected a number, got string 'NaN'");
  EXPECT_EQ(load_scene_file(dir / "s.json", {"render.samples=16", "image.width=32"}).image.width, 32);
}

} // namespace
} // namespace clr
