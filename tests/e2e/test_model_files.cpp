// glTF 2.0 and PLY files end to end: a glTF scene imported with its node
// transforms renders bit-identical to the hand-built JSON scene it is
// equivalent to; every glTF 2.0 and PLY file of Debian's assimp-testmodels
// renders finite or fails with one line naming it (the table is in
// tests/README.md); `clraster render model.glb` frames a model file with the
// default light rig, and fails with one line and exit 1 on a broken one.
#include "clraster/clraster.hpp"
#include "scene/scene_error.hpp"
#include "support/model_files.hpp"
#include "support/reference_compare.hpp"
#include "support/test_paths.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <map>
#include <sstream>

namespace clr::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

bool all_finite(const Image& img) {
  for (const float v : img.rgb)
    if (!std::isfinite(v))
      return false;
  return true;
}

// ------------------------------------------------------- glTF transforms vs JSON

// A quad (two triangles) in z = 0 with normals +z, written as glTF
// primitives and as the OBJ the JSON scene uses.
const std::vector<float> quad_positions = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0};
const std::vector<float> quad_normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
const std::vector<std::uint32_t> quad_indices = {0, 1, 2, 0, 2, 3};

std::string quad_obj() {
  std::ostringstream o;
  for (std::size_t i = 0; i < quad_positions.size(); i += 3)
    o << "v " << quad_positions[i] << " " << quad_positions[i + 1] << " " << quad_positions[i + 2] << "\n";
  o << "vn 0 0 1\n";
  for (std::size_t i = 0; i < quad_indices.size(); i += 3)
    o << "f " << quad_indices[i] + 1 << "//1 " << quad_indices[i + 1] + 1 << "//1 " << quad_indices[i + 2] + 1
      << "//1\n";
  return o.str();
}

// Parent: a 90-degree turn about y and a translation, as a matrix (exact in
// float); children: one translated and scaled by 2 (TRS), one translated
// (0, 1, 0) holding two primitives of different materials; a point light.
GltfBuilder hierarchy_model() {
  GltfBuilder b;
  const int pos = b.append_floats(quad_positions, "VEC3");
  const int nrm = b.append_floats(quad_normals, "VEC3");
  const int idx = b.append_indices(quad_indices);
  const json attrs = {{"POSITION", pos}, {"NORMAL", nrm}};
  b.doc["meshes"] = {{{"primitives", {{{"attributes", attrs}, {"indices", idx}, {"material", 0}}}}},
                     {{"primitives",
                       {{{"attributes", attrs}, {"indices", idx}, {"material", 1}},
                        {{"attributes", attrs}, {"indices", idx}, {"material", 0}}}}}};
  b.doc["materials"] = {
      {{"name", "red"},
       {"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 0.5}}}},
      {{"name", "blue"},
       {"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 1, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 1}}}}};
  b.doc["nodes"] = {{{"matrix", {0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0.5, 0, -1, 1}}, {"children", {1, 2}}},
                    {{"mesh", 0}, {"translation", {0, -0.5, 0.25}}, {"scale", {2, 2, 2}}},
                    {{"mesh", 1}, {"translation", {0, 1, 0}}},
                    {{"translation", {2, 2, 2}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}}};
  b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
  b.doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"intensity", 8}}};
  b.doc["scenes"] = {{{"nodes", {0, 3}}}};
  return b;
}

json base_scene() {
  return json::parse(R"({
    "format": "clraster-scene/1",
    "image": { "width": 64, "height": 48 },
    "camera": { "eye": [3, 1.5, 3], "target": [0.5, 0.25, -1], "fov_y": 50 },
    "lights": [ { "type": "ambient", "color": 0.125 } ]
  })");
}

TEST(ModelFiles, GltfTransformsRenderBitIdenticalToTheEquivalentJsonScene) {
  const fs::path dir = scratch_dir("model_files/transforms");
  const GltfBuilder b = hierarchy_model();
  write(dir / "h.bin", b.bin);
  write(dir / "h.gltf", b.gltf_text("h.bin"));
  write(dir / "quad.obj", quad_obj());
  json imported = base_scene();
  imported["import"] = {{{"file", "h.gltf"}}};
  // The same by hand: parent x child matrices (column-major), the materials
  // as the mapping gives them (ks 0.04; ns 2 / r^4 - 2: 30 and 1).
  json by_hand = base_scene();
  by_hand["materials"] = {{"red", {{"kd", {1, 0, 0}}, {"ks", 0.04f}, {"ns", 30}}},
                          {"blue", {{"kd", {0, 0, 1}}, {"ks", 0.04f}, {"ns", 1}}}};
  const json child0 = {0, 0, -2, 0, 0, 2, 0, 0, 2, 0, 0, 0, 0.75, -0.5, -1, 1};
  const json child1 = {0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0.5, 1, -1, 1};
  by_hand["objects"] = {{{"mesh", "quad.obj"}, {"material", "red"}, {"transform", {{"matrix", child0}}}},
                        {{"mesh", "quad.obj"}, {"material", "blue"}, {"transform", {{"matrix", child1}}}},
                        {{"mesh", "quad.obj"}, {"material", "red"}, {"transform", {{"matrix", child1}}}}};
  by_hand["lights"].push_back({{"type", "point"}, {"position", {2, 2, 2}}, {"intensity", 8}});
  const Scene a = load_scene_text(imported.dump(), dir, "imported.json");
  const Scene h = load_scene_text(by_hand.dump(), dir, "by_hand.json");
  ASSERT_EQ(a.objects.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_EQ(a.objects[i].model, h.objects[i].model) << "object " << i;
  const Image ia = render(a), ih = render(h);
  ASSERT_EQ(ia.rgb.size(), ih.rgb.size());
  std::size_t lit = 0;
  for (const float v : ia.rgb)
    lit += v > 0.2f;
  EXPECT_GT(lit, ia.rgb.size() / 50) << "the quads should cover part of the image";
  EXPECT_TRUE(ia.rgb == ih.rgb) << "imported glTF and hand-built JSON scene differ";
}

// ------------------------------------------------------- assimp-testmodels

const fs::path testmodels = "/usr/share/assimp/models";

// What each file does: "renders", or a fragment of its one-line error.
// The same table is in tests/README.md ("glTF 2.0 and PLY test models").
const std::map<std::string, std::string>& expected_outcomes() {
  static const std::map<std::string, std::string> table = {
#include "model_file_outcomes.inc"
  };
  return table;
}

std::string outcome(const fs::path& file) {
  try {
    const Scene s = load_scene_file(file, {"image.width=32", "image.height=24"});
    const Image img = render(s);
    return all_finite(img) ? "renders" : "NOT FINITE";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_THAT(m, StartsWith(file.generic_string() + ": ")) << "the message names the file";
    EXPECT_THAT(m, Not(HasSubstr("\n")));
    return m.substr(file.generic_string().size() + 2);
  }
}

TEST(ModelFiles, EveryAssimpTestModelRendersOrFailsWithOneLine) {
  if (!fs::exists(testmodels / "glTF2"))
    GTEST_SKIP() << "assimp-testmodels is not installed (scripts/install-deps.sh installs it)";
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(testmodels)) {
    const std::string ext = e.path().extension().string();
    const std::string rel = e.path().lexically_relative(testmodels).generic_string();
    const bool gltf2 = rel.starts_with("glTF2/") && (ext == ".gltf" || ext == ".glb");
    if (gltf2 || ext == ".ply")
      files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files.size(), expected_outcomes().size()) << "files added or removed: update the table";
  for (const fs::path& f : files) {
    const std::string rel = f.lexically_relative(testmodels).generic_string();
    const std::string got = outcome(f);
    const auto it = expected_outcomes().find(rel);
    if (it == expected_outcomes().end()) {
      ADD_FAILURE() << "not in the table: {\"" << rel << "\", \"" << got << "\"},";
      continue;
    }
    EXPECT_THAT(got, HasSubstr(it->second)) << rel;
  }
}

// ------------------------------------------------------- clraster render model

int run(const std::string& args, const fs::path& err) {
  const std::string cmd = clraster_binary().string() + " " + args + " 2>" + err.string();
  return WEXITSTATUS(std::system(cmd.c_str()));
}

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(ModelFiles, RenderCommandFramesAModelFileAndRefusesBrokenOnes) {
  const fs::path dir = scratch_dir("model_files/cli");
  GltfBuilder b = hierarchy_model();
  b.doc["scenes"][0]["nodes"] = {0}; // no light: the default rig
  write(dir / "m.glb", b.glb());
  PlyMesh ply;
  ply.positions = quad_positions;
  ply.faces = {{0, 1, 2, 3}};
  write(dir / "m.ply", ply.text(true));
  write(dir / "quad.obj", quad_obj());
  for (const std::string name : {"m.glb", "m.ply", "quad.obj"}) {
    const fs::path out = dir / (name + ".exr");
    ASSERT_EQ(run("render " + (dir / name).string() + " -o " + out.string() + " --width 40 --height 30", dir / "e"), 0)
        << name << ": " << text_of(dir / "e");
    const Scene s = load_scene_file(dir / name, {"image.width=40", "image.height=30"});
    EXPECT_EQ(s.lights.size(), 3u) << "the default rig";
    const Image img = render(s);
    std::size_t lit = 0;
    for (std::size_t i = 0; i < img.rgb.size(); i += 3)
      lit += img.rgb[i] + img.rgb[i + 1] + img.rgb[i + 2] > 0.3f;
    EXPECT_GT(lit, img.rgb.size() / 3 / 20) << name << ": the framed model covers part of the image";
    EXPECT_TRUE(fs::exists(out));
  }
  const std::string glb = b.glb();
  write(dir / "cut.glb", glb.substr(0, glb.size() / 2));
  EXPECT_EQ(run("render " + (dir / "cut.glb").string() + " -o " + (dir / "cut.png").string(), dir / "e"), 1);
  const std::string e = text_of(dir / "e");
  EXPECT_THAT(e, StartsWith("clraster: " + (dir / "cut.glb").string() + ": "));
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << e;
  EXPECT_FALSE(fs::exists(dir / "cut.png"));
}

} // namespace
} // namespace clr::test
