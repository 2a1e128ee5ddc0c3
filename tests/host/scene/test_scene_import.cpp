// A scene's `import` (host/scene/scene_import.cpp) and model files rendered
// directly (host/scene/model_scene.cpp): node instances as objects sharing
// meshes, the import's transform on objects, lights and camera, the camera
// rules, the object settings, and the framing camera and default rig.
#include "scene/mesh_load.hpp"
#include "scene/model_scene.hpp"

#include "scene_test_util.hpp"
#include "support/model_files.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace clr {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::error_of;
using test::GltfBuilder;
using test::write_file;
using ::testing::HasSubstr;

// One triangle mesh used by two nodes (translated by x = 1 and x = -1), a
// point light at y = 4 and a camera at z = 5.
GltfBuilder two_instances() {
  GltfBuilder b;
  const int pos = b.append_floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int idx = b.append_indices({0, 1, 2});
  b.doc["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", pos}}}, {"indices", idx}}}}});
  b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
  b.doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"intensity", 2}}};
  b.doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.75}, {"aspectRatio", 1}, {"znear", 0.5}}}}};
  b.doc["nodes"] = {{{"mesh", 0}, {"translation", {1, 0, 0}}},
                    {{"mesh", 0}, {"translation", {-1, 0, 0}}},
                    {{"translation", {0, 4, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}},
                    {{"translation", {0, 0, 5}}, {"camera", 0}}};
  b.doc["scenes"] = {{{"nodes", {0, 1, 2, 3}}}};
  return b;
}

struct ImportTest : ::testing::Test {
  fs::path dir = test::test_scratch();
  json scene = test::minimal_scene();
  void SetUp() override { write_file(dir / "m.glb", two_instances().glb()); }
  Scene load() { return test::load_json(scene, dir); }
  std::string error() {
    return error_of([&] { load(); });
  }
};

TEST_F(ImportTest, NodeInstancesBecomeObjectsSharingTheirMesh) {
  scene["import"] = {{{"file", "m.glb"}, {"transform", {{"translate", {0, 0, -3}}}}}};
  const Scene s = load();
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].mesh, s.objects[1].mesh);
  EXPECT_EQ(glm::dvec3(s.objects[0].model[3]), glm::dvec3(1, 0, -3)); // import transform after the node's
  EXPECT_EQ(glm::dvec3(s.objects[1].model[3]), glm::dvec3(-1, 0, -3));
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].position, glm::dvec3(0, 4, -3));
  EXPECT_EQ(s.camera.eye, glm::dvec3(0, 0, 5)); // the scene's: camera not asked for
  EXPECT_THAT(s.source_files, ::testing::Contains(dir / "m.glb"));
}

TEST_F(ImportTest, CameraFromTheFileReplacesAMissingSceneCamera) {
  scene.erase("camera");
  scene["import"] = {{{"file", "m.glb"}, {"camera", true}, {"transform", {{"translate", {0, 1, 0}}}}}};
  const Scene s = load();
  EXPECT_EQ(s.camera.eye, glm::dvec3(0, 1, 5));
  EXPECT_EQ(s.camera.target, glm::dvec3(0, 1, 4));
  EXPECT_NEAR(s.camera.fov_y_deg, 0.75 * 180 / 3.14159265358979323846, 1e-4);
  EXPECT_NEAR(s.camera.near, 0.5, 1e-9);
}

TEST_F(ImportTest, CameraRules) {
  scene["import"] = {{{"file", "m.glb"}, {"camera", true}}};
  EXPECT_THAT(error(), HasSubstr("test.json: import[0].camera: is true, but the scene has a 'camera' too"));
  scene.erase("camera");
  scene["import"].push_back({{"file", "m.glb"}, {"camera", true}});
  EXPECT_THAT(error(), HasSubstr("test.json: import[1].camera: is true for a second import"));
  scene["import"] = {{{"file", "m.glb"}, {"camera", false}}};
  EXPECT_THAT(error(), HasSubstr("test.json: camera: missing required key"));
  write_file(dir / "q.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  scene["import"] = {{{"file", "q.obj"}, {"camera", true}}};
  EXPECT_THAT(error(),
              HasSubstr("test.json: import[0].camera: " + (dir / "q.obj").generic_string() + " has no camera"));
}

TEST_F(ImportTest, LightsCanBeLeftOutAndSettingsApplyToEveryObject) {
  scene["materials"] = {{"grey", {{"kd", 0.5}}}};
  scene["import"] = {{{"file", "m.glb"},
                      {"lights", false},
                      {"material", "grey"},
                      {"shading", "flat"},
                      {"cull", "none"},
                      {"casts_shadows", false}}};
  const Scene s = load();
  EXPECT_TRUE(s.lights.empty());
  for (const Object& o : s.objects) {
    EXPECT_EQ(o.material_override, 0);
    EXPECT_EQ(o.shading, Shading::flat);
    EXPECT_EQ(o.cull, Cull::none);
    EXPECT_FALSE(o.casts_shadows);
  }
}

TEST_F(ImportTest, BadImportsNameKeyAndReason) {
  scene["import"] = {{{"file", "m.glb"}, {"camra", true}}};
  EXPECT_THAT(error(), HasSubstr("import[0].camra: unknown key (did you mean 'camera'?)"));
  scene["import"] = {{{"file", "nothing.glb"}}};
  EXPECT_THAT(error(),
              HasSubstr("import[0].file: " + (dir / "nothing.glb").generic_string() + ": mesh file not found"));
  scene["import"] = {{{"file", ""}}};
  EXPECT_THAT(error(), HasSubstr("import[0].file: empty file path"));
  scene["import"] = {{{"lights", true}}};
  EXPECT_THAT(error(), HasSubstr("import[0].file: missing required key"));
  scene["import"] = {{{"file", "m.glb"}, {"normals", "mesh"}}};
  EXPECT_THAT(error(), HasSubstr("import[0].normals: "));
  scene["import"] = json::object();
  EXPECT_THAT(error(), HasSubstr("import: expected an array"));
}

TEST_F(ImportTest, TheSameFileImportedTwiceIsReadOnce) {
  scene["import"] = {{{"file", "m.glb"}}, {{"file", "./m.glb"}, {"transform", {{"translate", {0, 2, 0}}}}}};
  const Scene s = load();
  ASSERT_EQ(s.objects.size(), 4u);
  EXPECT_EQ(s.objects[0].mesh, s.objects[3].mesh);
  EXPECT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(std::count(s.source_files.begin(), s.source_files.end(), dir / "m.glb"), 1);
}

TEST_F(ImportTest, BlendMaterialsMakeTransparentObjectsAndMaskedOnesStayOpaque) {
  GltfBuilder b = two_instances();
  b.doc["materials"] = {{{"alphaMode", "BLEND"}, {"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.25}}}}},
                        {{"alphaMode", "MASK"}, {"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.75}}}}}};
  b.doc["meshes"].push_back(b.doc["meshes"][0]);
  b.doc["meshes"][0]["primitives"][0]["material"] = 0;
  b.doc["meshes"][1]["primitives"][0]["material"] = 1;
  b.doc["nodes"][1]["mesh"] = 1;
  write_file(dir / "alpha.glb", b.glb());
  scene["import"] = {{{"file", "alpha.glb"}}};
  const Scene s = load();
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_TRUE(s.objects[0].transparent); // blended by render.transparency.method
  EXPECT_EQ(s.objects[0].cull, Cull::none);
  EXPECT_FALSE(s.objects[0].casts_shadows);
  EXPECT_FALSE(s.objects[1].transparent); // 0.75 >= the default cutoff 0.5
  EXPECT_EQ(s.materials[s.objects[0].material_of(0)].alpha, 0.25f);
}

TEST(ModelScene, FramesTheBoundsAndAddsTheDefaultRigWhenTheFileHasNone) {
  const fs::path dir = test::test_scratch();
  GltfBuilder b = two_instances();
  b.doc["scenes"][0]["nodes"] = {0, 1}; // no light, no camera
  write_file(dir / "bare.glb", b.glb());
  const json doc = model_scene_document(dir / "bare.glb", "bare.glb", {});
  EXPECT_EQ(doc["lights"].size(), 3u);
  const glm::dvec3 target(doc["camera"]["target"][0], doc["camera"]["target"][1], doc["camera"]["target"][2]);
  EXPECT_EQ(target, glm::dvec3(0.5, 0.5, 0)); // the centre of x in [-1, 2], y in [0, 1]
  EXPECT_FALSE(doc["import"][0]["camera"].get<bool>());
  write_file(dir / "full.glb", two_instances().glb());
  const json full = model_scene_document(dir / "full.glb", "full.glb", {});
  EXPECT_FALSE(full.contains("camera"));
  EXPECT_FALSE(full.contains("lights"));
  EXPECT_TRUE(full["import"][0]["camera"].get<bool>());
  const Scene s = load_scene_file(dir / "full.glb", {"image.width=16"});
  EXPECT_EQ(s.image.width, 16);
  EXPECT_EQ(s.camera.eye, glm::dvec3(0, 0, 5));
  EXPECT_EQ(s.lights.size(), 1u);
}

} // namespace
} // namespace clr
