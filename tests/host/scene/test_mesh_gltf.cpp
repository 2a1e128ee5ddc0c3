// glTF 2.0 and PLY loading through assimp (host/scene/mesh_assimp.cpp): the
// node hierarchy flattened with its transforms, several primitives, the
// metallic-roughness mapping, alpha modes, lights and cameras, PLY normals
// and colours, and one-line errors for broken files. Every file is written
// by the test (tests/support/model_files.hpp).
#include "image/image_write.hpp"
#include "scene/mesh_assimp.hpp"
#include "scene/mesh_load.hpp"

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
using ::testing::Not;
using ::testing::StartsWith;

// One mesh of two triangle primitives (materials "red" and "gold") under a
// parent node translated by (1, 2, 3) and a child scaled by 2.
GltfBuilder two_primitives() {
  GltfBuilder b;
  const int pos = b.append_floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int nrm = b.append_floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int uv = b.append_floats({0, 0, 1, 0, 0, 1}, "VEC2");
  const int idx = b.append_indices({0, 1, 2});
  const json attributes = {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}};
  b.doc["meshes"].push_back({{"primitives",
                              {{{"attributes", attributes}, {"indices", idx}, {"material", 0}},
                               {{"attributes", attributes}, {"indices", idx}, {"material", 1}}}}});
  b.doc["materials"] = {
      {{"name", "red"},
       {"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 0.5}}}},
      {{"name", "gold"},
       {"pbrMetallicRoughness", {{"baseColorFactor", {1, 0.5, 0.25, 1}}, {"metallicFactor", 1}}},
       {"emissiveFactor", {0.125, 0.25, 0.5}}}};
  b.doc["nodes"] = {{{"translation", {1, 2, 3}}, {"children", {1}}}, {{"mesh", 0}, {"scale", {2, 2, 2}}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  return b;
}

fs::path write_gltf(const fs::path& dir, const GltfBuilder& b) {
  write_file(dir / "m.bin", b.bin);
  return write_file(dir / "m.gltf", b.gltf_text("m.bin"));
}

MeshData load(const fs::path& file) {
  return load_mesh(file, file.filename().string());
}

TEST(SceneGltf, HierarchyAndPrimitivesFlattenIntoOneMesh) {
  const MeshData m = load(write_gltf(test::test_scratch(), two_primitives()));
  ASSERT_EQ(m.triangles.size(), 2u);
  ASSERT_EQ(m.positions.size(), 6u);
  EXPECT_EQ(m.positions[0], glm::vec3(1, 2, 3)); // parent translate after child scale
  EXPECT_EQ(m.positions[1], glm::vec3(3, 2, 3));
  EXPECT_EQ(m.positions[2], glm::vec3(1, 4, 3));
  EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 0.5f)); // inverse transpose, renormalised by build_mesh
  ASSERT_EQ(m.uvs.size(), 6u);
  EXPECT_TRUE(m.all_corners_have_normals());
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.tri_material, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(m.materials[0].name, "m.gltf:red");
  const Mesh mesh = build_mesh(m, NormalSource::file_or_area);
  EXPECT_EQ(mesh.uvs.size(), mesh.positions.size());
  EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, 1));
}

TEST(SceneGltf, MetallicRoughnessMapsOntoPhong) {
  const MeshData m = load(write_gltf(test::test_scratch(), two_primitives()));
  const Material& red = m.materials[0];
  EXPECT_EQ(red.kd, glm::vec3(1, 0, 0));
  EXPECT_EQ(red.ka, red.kd);
  EXPECT_EQ(red.ks, glm::vec3(0.04f));
  EXPECT_FLOAT_EQ(red.ns, 30.0f); // 2 / 0.5^4 - 2
  EXPECT_EQ(red.alpha, 1.0f);
  const Material& gold = m.materials[1];
  EXPECT_EQ(gold.kd, glm::vec3(0));
  EXPECT_EQ(gold.ks, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_FLOAT_EQ(gold.ns, 1.0f); // roughness 1 (the default): the widest lobe
  EXPECT_EQ(gold.ke, glm::vec3(0.125f, 0.25f, 0.5f));
}

TEST(SceneGltf, AlphaModes) {
  GltfBuilder b = two_primitives();
  b.doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {1, 0, 0, 0.5};
  b.doc["materials"][1]["pbrMetallicRoughness"]["baseColorFactor"] = {1, 0, 0, 0.5};
  const fs::path dir = test::test_scratch();
  EXPECT_EQ(load(write_gltf(dir, b)).materials[0].alpha, 1.0f); // OPAQUE: alpha ignored
  b.doc["materials"][0]["alphaMode"] = "BLEND";
  b.doc["materials"][1]["alphaMode"] = "MASK";
  b.doc["materials"][1]["alphaCutoff"] = 0.6;
  MeshData m = load(write_gltf(dir, b));
  EXPECT_EQ(m.materials[0].alpha, 0.5f);
  EXPECT_EQ(m.materials[0].alpha_mode, AlphaMode::blend);
  // MASK: a cut-out with the base alpha and the cutoff (the alpha test per sample)
  EXPECT_EQ(m.materials[1].alpha, 0.5f);
  EXPECT_EQ(m.materials[1].alpha_mode, AlphaMode::mask);
  EXPECT_EQ(m.materials[1].alpha_cutoff, 0.6f);
  b.doc["materials"][1]["alphaCutoff"] = 0;
  EXPECT_EQ(load(write_gltf(dir, b)).materials[1].alpha_cutoff, 1e-6f); // glTF's 0 keeps every sample
}

TEST(SceneGltf, EmbeddedExternalAndBinaryBuffersLoadAlike) {
  const GltfBuilder b = two_primitives();
  const fs::path dir = test::test_scratch();
  const MeshData ext = load(write_gltf(dir, b));
  const MeshData emb = load(write_file(dir / "e.gltf", b.embedded()));
  const MeshData glb = load(write_file(dir / "g.glb", b.glb()));
  EXPECT_EQ(ext.positions, emb.positions);
  EXPECT_EQ(ext.positions, glb.positions);
  EXPECT_EQ(ext.normals, glb.normals);
  EXPECT_EQ(glb.tri_material, ext.tri_material);
}

TEST(SceneGltf, MirroringNodeReversesWinding) {
  GltfBuilder b = two_primitives();
  b.doc["nodes"][1]["scale"] = {-1, 1, 1};
  const MeshData m = load(write_gltf(test::test_scratch(), b));
  EXPECT_EQ(m.positions[m.triangles[0][1].v], glm::vec3(1, 3, 3)); // corners 1 and 2 swapped
  EXPECT_EQ(m.positions[m.triangles[0][2].v], glm::vec3(0, 2, 3));
}

TEST(SceneGltf, LightsAndCamerasInFileSpace) {
  GltfBuilder b = two_primitives();
  b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
  b.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "point"}, {"color", {1, 0.5, 0.25}}, {"intensity", 4}},
      {{"type", "spot"}, {"intensity", 2}, {"spot", {{"outerConeAngle", 0.5}}}},
      {{"type", "directional"}}};
  b.doc["cameras"] = {
      {{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"aspectRatio", 1.5}, {"znear", 0.25}, {"zfar", 50}}}}};
  b.doc["cameras"].push_back(
      {{"type", "orthographic"}, {"orthographic", {{"xmag", 2}, {"ymag", 1.5}, {"znear", 0.5}, {"zfar", 9}}}});
  b.doc["nodes"].push_back({{"translation", {0, 5, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  b.doc["nodes"].push_back({{"rotation", {-0.70710678, 0, 0, 0.70710678}}, // -90 degrees about x: looks down
                            {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
  b.doc["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}});
  b.doc["nodes"].push_back({{"translation", {0, 0, 10}}, {"camera", 0}});
  b.doc["nodes"].push_back({{"camera", 1}});
  b.doc["scenes"][0]["nodes"] = {0, 2, 3, 4, 5, 6};
  const ModelFile f = read_model_file(write_gltf(test::test_scratch(), b), "m.gltf", {});
  ASSERT_EQ(f.lights.size(), 3u);
  EXPECT_EQ(f.lights[0].type, LightType::point);
  EXPECT_NEAR(f.lights[0].position.y, 5, 1e-9);
  EXPECT_NEAR(f.lights[0].color.g, 2.0, 1e-6); // colour x intensity
  EXPECT_EQ(f.lights[1].type, LightType::spot);
  EXPECT_NEAR(f.lights[1].direction.y, -1, 1e-6);
  EXPECT_NEAR(f.lights[1].cutoff_deg, 0.5 * 180 / 3.14159265358979323846, 1e-4);
  EXPECT_EQ(f.lights[2].type, LightType::directional);
  EXPECT_NEAR(f.lights[2].direction.z, -1, 1e-9);
  ASSERT_EQ(f.cameras.size(), 2u);
  EXPECT_EQ(f.cameras[1].camera.projection, Projection::orthographic);
  EXPECT_NEAR(f.cameras[1].camera.ortho_height, 3, 1e-6); // 2 * ymag
  const Camera& c = f.cameras[0].camera;
  EXPECT_NEAR(c.eye.z, 10, 1e-9);
  EXPECT_NEAR(c.target.z, 9, 1e-9);
  EXPECT_NEAR(c.fov_y_deg, 0.5 * 180 / 3.14159265358979323846, 1e-4);
  EXPECT_NEAR(c.near, 0.25, 1e-9);
  EXPECT_NEAR(c.far, 50, 1e-9);
}

TEST(SceneGltf, CamerasOfTheSampleFile) {
  const fs::path file = "/usr/share/assimp/models/glTF2/cameras/Cameras.gltf";
  if (!fs::exists(file))
    GTEST_SKIP() << "assimp-testmodels is not installed (scripts/install-deps.sh installs it)";
  const ModelFile f = read_model_file(file, "Cameras.gltf", {});
  ASSERT_EQ(f.cameras.size(), 2u);
  EXPECT_NEAR(f.cameras[0].camera.fov_y_deg, 0.7 * 180 / 3.14159265358979323846, 1e-4); // yfov 0.7
  EXPECT_EQ(f.cameras[1].camera.projection, Projection::orthographic);
  EXPECT_NEAR(f.cameras[1].camera.ortho_height, 2, 1e-6); // 2 * ymag
  EXPECT_NEAR(f.cameras[1].camera.eye.z, 3, 1e-6);
}

// The base colour map becomes map_kd (a file beside the model); a missing
// one is one warning naming the model, the material and the texture, and the
// material renders with its factors.
TEST(SceneGltf, BaseColourMapIsReadAndAMissingOneIsAWarning) {
  GltfBuilder b = two_primitives();
  b.doc["images"] = {{{"uri", "tex.png"}}};
  b.doc["textures"] = {{{"source", 0}}};
  b.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  const MeshData missing = load(write_gltf(test::test_scratch("missing"), b));
  ASSERT_EQ(missing.warnings.size(), 1u);
  EXPECT_THAT(missing.warnings[0], StartsWith("m.gltf: material 'red' base colour map: texture '"));
  EXPECT_THAT(missing.warnings[0], HasSubstr("tex.png': no such file; the material renders without it"));
  EXPECT_FALSE(missing.materials.at(0).maps.kd);
  const fs::path dir = test::test_scratch("present");
  const fs::path gltf = write_gltf(dir, b);
  const float white = 1.0f;
  write_image(dir / "tex.png", 1, 1, 1, &white); // 1 x 1, 8-bit grey 255
  const MeshData present = load(gltf);
  EXPECT_TRUE(present.warnings.empty()) << present.warnings.at(0);
  ASSERT_TRUE(present.materials.at(0).maps.kd);
  EXPECT_FLOAT_EQ(present.materials.at(0).maps.kd->levels[0].texels[0].x, 1.0f);
  EXPECT_TRUE(load(write_gltf(test::test_scratch("plain"), two_primitives())).warnings.empty());
}

// A one-line message beginning with the file's label.
void expect_one_line(const std::string& e, const std::string& label, const std::string& reason) {
  EXPECT_THAT(e, StartsWith(label + ": "));
  EXPECT_THAT(e, HasSubstr(reason));
  EXPECT_THAT(e, Not(HasSubstr("\n")));
}

TEST(SceneGltf, OtherPrimitiveModesAreRejected) {
  for (const int mode : {0, 1, 2, 3}) { // POINTS, LINES, LINE_LOOP, LINE_STRIP
    GltfBuilder b = two_primitives();
    b.doc["meshes"][0]["primitives"][1]["mode"] = mode;
    const std::string e = error_of([&] { load(write_gltf(test::test_scratch(), b)); });
    expect_one_line(e, "m.gltf", "only triangles are rendered");
  }
}

TEST(SceneGltf, BrokenFilesGiveOneLineErrors) {
  const fs::path dir = test::test_scratch();
  const GltfBuilder good = two_primitives();
  const std::string glb = good.glb();
  for (const std::size_t keep : {std::size_t(0), std::size_t(8), std::size_t(30), glb.size() - 10})
    expect_one_line(error_of([&] { load(write_file(dir / "t.glb", glb.substr(0, keep))); }), "t.glb", "");
  GltfBuilder bad_accessor = two_primitives();
  bad_accessor.doc["accessors"][0]["count"] = 1000; // past the buffer view
  expect_one_line(error_of([&] { load(write_gltf(dir, bad_accessor)); }), "m.gltf", "");
  GltfBuilder bad_index = two_primitives();
  bad_index.doc["accessors"][0]["bufferView"] = 99;
  expect_one_line(error_of([&] { load(write_gltf(dir, bad_index)); }), "m.gltf", "");
  write_file(dir / "missing.gltf", good.gltf_text("nowhere.bin"));
  expect_one_line(error_of([&] { load(dir / "missing.gltf"); }), "missing.gltf",
                  "names 'nowhere.bin', which cannot be read: mesh file not found");
  expect_one_line(error_of([&] { load(dir / "absent.glb"); }), "absent.glb", "mesh file not found");
  write_file(dir / "garbage.gltf", "{ not json");
  expect_one_line(error_of([&] { load(dir / "garbage.gltf"); }), "garbage.gltf", "cannot be read");
}

TEST(SceneGltf, IndicesPastTheVerticesAreRejected) {
  GltfBuilder b;
  const int pos = b.append_floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int idx = b.append_indices({0, 1, 7});
  b.doc["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", pos}}}, {"indices", idx}}}}});
  b.doc["nodes"] = {{{"mesh", 0}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  const std::string e = error_of([&] { load(write_gltf(test::test_scratch(), b)); });
  EXPECT_THAT(e, StartsWith("m.gltf: "));
  EXPECT_THAT(e, Not(HasSubstr("\n")));
  EXPECT_NE(e, "<no error>");
}

TEST(ScenePly, AsciiAndBinaryWithNormalsAndColours) {
  test::PlyMesh p;
  p.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0};
  p.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  p.colours = {255, 0, 0, 255, 0, 0, 255, 0, 0, 255, 0, 0, 0, 255, 0};
  p.faces = {{0, 1, 2, 3}, {1, 4, 2}};
  const fs::path dir = test::test_scratch();
  for (const bool binary : {false, true}) {
    const MeshData m = load(write_file(dir / (binary ? "b.ply" : "a.ply"), p.text(binary)));
    ASSERT_EQ(m.positions.size(), 5u);
    EXPECT_EQ(m.faces, 2u);
    ASSERT_EQ(m.triangles.size(), 3u); // the quad split as the fan (0, 1, 2), (0, 2, 3)
    EXPECT_EQ(m.triangles[1][2].v, 3u);
    EXPECT_TRUE(m.all_corners_have_normals());
    ASSERT_EQ(m.materials.size(), 2u); // red, and the mean of red, green, red corners
    EXPECT_EQ(m.materials[m.tri_material[0]].kd, glm::vec3(1, 0, 0));
    EXPECT_EQ(m.tri_material[0], m.tri_material[1]);
    EXPECT_NEAR(m.materials[m.tri_material[2]].kd.g, 85.0 / 255, 1e-6);
  }
}

TEST(ScenePly, WithoutColoursUsesTheDefaultMaterialAndComputedNormals) {
  test::PlyMesh p;
  p.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  p.faces = {{0, 1, 2}};
  const MeshData m = load(write_file(test::test_scratch() / "p.ply", p.text(true)));
  EXPECT_TRUE(m.materials.empty());
  EXPECT_EQ(m.tri_material, (std::vector<std::uint32_t>{MeshData::kDefaultMaterial}));
  EXPECT_FALSE(m.all_corners_have_normals());
  EXPECT_EQ(build_mesh(m, NormalSource::file_or_area).normals[0], glm::vec3(0, 0, 1));
}

TEST(ScenePly, PointCloudAndTruncatedFilesAreRejected) {
  test::PlyMesh p;
  p.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const fs::path dir = test::test_scratch();
  expect_one_line(error_of([&] { load(write_file(dir / "cloud.ply", p.text(false))); }), "cloud.ply", "");
  p.faces = {{0, 1, 2}};
  const std::string bin = p.text(true);
  expect_one_line(error_of([&] { load(write_file(dir / "cut.ply", bin.substr(0, bin.size() - 6))); }), "cut.ply", "");
}

} // namespace
} // namespace clr
