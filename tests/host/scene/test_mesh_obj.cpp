// OBJ/MTL loading: fan splitting, index forms, negative indices, vertex
// layouts for file and computed normals, MTL mapping (incl. Tr), the assimp
// test models (valid and deliberately broken) and the shared test meshes.
#include "scene/mesh_obj.hpp"

#include "scene_test_util.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sstream>

namespace clr {
namespace {

namespace fs = std::filesystem;
using test::error_of;
using test::write_file;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

const fs::path assimp = "/usr/share/assimp/models";

MeshData load_text(const std::string& name, const std::string& text, const std::string& mtl_name = "",
                   const std::string& mtl = "") {
  const fs::path dir = test::test_scratch(name);
  if (!mtl_name.empty())
    write_file(dir / mtl_name, mtl);
  return load_obj(write_file(dir / (name + ".obj"), text), name + ".obj");
}

std::string load_error(const std::string& name, const std::string& text, const std::string& mtl_name = "",
                       const std::string& mtl = "") {
  return error_of([&] { load_text(name, text, mtl_name, mtl); });
}

std::vector<glm::uvec3> position_triangles(const MeshData& obj) {
  std::vector<glm::uvec3> out;
  for (const auto& t : obj.triangles)
    out.emplace_back(t[0].v, t[1].v, t[2].v);
  return out;
}

const std::string five_vertices = "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\n";

TEST(SceneMeshObj, QuadIsSplitAsFan) {
  const MeshData obj = load_text("quad", test::small_obj());
  EXPECT_EQ(obj.faces, 1u);
  EXPECT_EQ(position_triangles(obj), (std::vector<glm::uvec3>{{0, 1, 2}, {0, 2, 3}}));
}

TEST(SceneMeshObj, PentagonIsSplitAsFan) {
  const MeshData obj = load_text("pentagon", five_vertices + "f 1 2 3 4 5\n");
  EXPECT_EQ(position_triangles(obj), (std::vector<glm::uvec3>{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}));
}

TEST(SceneMeshObj, FanStartsAtTheFirstCornerAsWritten) {
  const MeshData obj = load_text("rotated", five_vertices + "f 3 4 5 1 2\n");
  EXPECT_EQ(position_triangles(obj), (std::vector<glm::uvec3>{{2, 3, 4}, {2, 4, 0}, {2, 0, 1}}));
}

TEST(SceneMeshObj, FacesWithMoreThan255Corners) {
  // More corners than an unsigned char counts (tinyobjloader, used before, wrapped there).
  std::ostringstream text, face;
  face << "f";
  for (int i = 0; i < 300; ++i) {
    text << "v " << std::cos(i * 0.02) << " " << std::sin(i * 0.02) << " 0\n";
    face << " " << i + 1;
  }
  const MeshData obj = load_text("big_face", text.str() + face.str() + "\nf 1 2 3\n");
  ASSERT_EQ(obj.triangles.size(), 298u + 1u);
  EXPECT_EQ(position_triangles(obj)[297], glm::uvec3(0, 298, 299));
  EXPECT_EQ(position_triangles(obj)[298], glm::uvec3(0, 1, 2));
}

TEST(SceneMeshObj, NegativeIndicesAreRelative) {
  const MeshData obj = load_text("negative", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"
                                             "v 5 5 5\nf -4 -1 -2\n");
  EXPECT_EQ(position_triangles(obj), (std::vector<glm::uvec3>{{0, 1, 2}, {0, 3, 2}}));
}

TEST(SceneMeshObj, AllIndexForms) {
  const MeshData obj = load_text("forms", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                          "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
                                          "f 1 2 3\nf 1/1 2/2 3/3\nf 1//1 2//2 3//3\nf 1/1/1 2/2/2 3/3/3\n"
                                          "f -3/-3/-3 -2//-2 -1/-1/-1\n");
  ASSERT_EQ(obj.triangles.size(), 5u);
  for (const auto& t : obj.triangles)
    EXPECT_EQ(glm::uvec3(t[0].v, t[1].v, t[2].v), glm::uvec3(0, 1, 2));
  EXPECT_EQ(obj.triangles[0][0].vn, MeshData::kNoNormal);
  EXPECT_EQ(obj.triangles[1][2].vn, MeshData::kNoNormal);
  EXPECT_EQ(obj.triangles[2][2].vn, 2u);
  EXPECT_EQ(obj.triangles[4][1].vn, 1u);
  EXPECT_EQ(obj.first_corner_without_normal, "line 10");
}

TEST(SceneMeshObj, CrOnlyAndCrLfLineEndings) {
  EXPECT_EQ(load_text("cr", "v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r").triangles.size(), 1u);
  EXPECT_EQ(load_text("crlf", "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3").triangles.size(), 1u);
  // Line numbers count CR-only lines as lines.
  EXPECT_THAT(load_error("cr_bad", "v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 7\r"), HasSubstr("line 4"));
}

const std::string cube_with_normals =
    "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
    "vn 0 0 -2\nvn 0 0 1\nvn 0 -1 0\nvn 0 1 0\nvn -1 0 0\nvn 1 0 0\n"
    "f 1//1 4//1 3//1 2//1\nf 5//2 6//2 7//2 8//2\nf 1//3 2//3 6//3 5//3\n"
    "f 4//4 8//4 7//4 3//4\nf 1//5 5//5 8//5 4//5\nf 2//6 3//6 7//6 6//6\n";

TEST(SceneMeshObj, FileNormalsGiveOneVertexPerPositionNormalPair) {
  const MeshData obj = load_text("cube_vn", cube_with_normals);
  ASSERT_TRUE(obj.all_corners_have_normals());
  for (const NormalSource mode : {NormalSource::mesh, NormalSource::file_or_area}) {
    const Mesh m = build_mesh(obj, mode);
    EXPECT_EQ(m.positions.size(), 24u);
    EXPECT_EQ(m.triangles.size(), 12u);
    EXPECT_EQ(m.normals[0], glm::vec3(0, 0, -1)); // "vn 0 0 -2" renormalised
    for (const glm::vec3& n : m.normals)
      EXPECT_FLOAT_EQ(glm::length(n), 1.0f);
    // The first triangle (1, 4, 3) keeps its positions in order.
    EXPECT_EQ(m.positions[m.triangles[0][1]], glm::vec3(-1, 1, -1));
  }
}

TEST(SceneMeshObj, ComputedNormalsGiveOneVertexPerPosition) {
  const MeshData obj = load_text("cube_vn2", cube_with_normals + "v 9 9 9\n");
  const Mesh m = build_mesh(obj, NormalSource::angle);
  ASSERT_EQ(m.positions.size(), 9u); // every OBJ position, even the unused one
  EXPECT_EQ(position_triangles(obj)[0], m.triangles[0]);
  EXPECT_NEAR(glm::length(m.normals[6] - glm::normalize(glm::vec3(1, 1, 1))), 0.0f, 1e-6f);
  EXPECT_EQ(m.normals[8], glm::vec3(0.0f));
}

TEST(SceneMeshObj, DefaultNormalsFallBackToAreaWhenSomeCornerLacksOne) {
  const MeshData obj = load_text("partial_vn", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\n"
                                               "f 1//1 2//1 3//1\nf 2 4 3\n");
  EXPECT_EQ(obj.first_corner_without_normal, "line 7");
  const Mesh m = build_mesh(obj, NormalSource::file_or_area);
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.normals[3], glm::vec3(0, 0, 1));
  EXPECT_THAT(error_of([&] { build_mesh(obj, NormalSource::mesh); }),
              HasSubstr("partial_vn.obj: line 7: face corner without a normal"));
}

TEST(SceneMeshObj, ZeroLengthFileNormalStaysZero) {
  const MeshData obj = load_text("zero_vn", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n");
  const Mesh m = build_mesh(obj, NormalSource::mesh);
  EXPECT_EQ(m.normals[0], glm::vec3(0.0f));
}

TEST(SceneMeshObj, ZeroAreaFacesAreKept) {
  const MeshData obj = load_text("degenerate", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n");
  const Mesh m = build_mesh(obj, NormalSource::area);
  EXPECT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.normals[2], glm::vec3(0.0f)); // only on the zero-area face
  EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1));
}

const std::string mtl_text = "# materials\n"
                             "newmtl full\nKa 0.1 0.2 0.3\nKd 0.4 0.5 0.6\nKs 0.7\nKe 0 0.1 0\nNs 10\nd 0.25\nillum 2\n"
                             "newmtl tr\nKd 0.5 0.5 0.5\nTr 0.3\n"
                             "newmtl both\nd 0.9\nTr 0.5\n"
                             "newmtl empty\n"
                             "newmtl with spaces in name\nKd 0 1 0\n";

TEST(SceneMeshObj, MtlMapping) {
  const MeshData obj = load_text("mtl",
                                 std::string("mtllib m.mtl\n") + test::small_obj() +
                                     "usemtl full\nf 1 2 3\nusemtl tr\nf 1 2 3\nusemtl both\nf 1 2 3\n"
                                     "usemtl empty\nf 1 2 3\nusemtl with spaces in name\nf 1 2 3\n",
                                 "m.mtl", mtl_text);
  ASSERT_EQ(obj.materials.size(), 5u);
  const Material& full = obj.materials[0];
  EXPECT_EQ(full.name, "mtl.obj:full");
  EXPECT_EQ(full.ka, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(full.kd, glm::vec3(0.4f, 0.5f, 0.6f));
  EXPECT_EQ(full.ks, glm::vec3(0.7f));
  EXPECT_EQ(full.ke, glm::vec3(0, 0.1f, 0));
  EXPECT_EQ(full.ns, 10.0f);
  EXPECT_EQ(full.alpha, 0.25f);
  const Material& tr = obj.materials[1];
  EXPECT_FLOAT_EQ(tr.alpha, 0.7f);               // Tr = 1 - d
  EXPECT_EQ(tr.ka, glm::vec3(0.5f));             // ka defaults to kd
  EXPECT_FLOAT_EQ(obj.materials[2].alpha, 0.9f); // d wins over Tr
  const Material& empty = obj.materials[3];      // contract defaults
  EXPECT_EQ(empty.kd, glm::vec3(0.8f));
  EXPECT_EQ(empty.ka, glm::vec3(0.8f));
  EXPECT_EQ(empty.ks, glm::vec3(0.0f));
  EXPECT_EQ(empty.ke, glm::vec3(0.0f));
  EXPECT_EQ(empty.ns, 32.0f);
  EXPECT_EQ(empty.alpha, 1.0f);
  EXPECT_EQ(obj.materials[4].name, "mtl.obj:with spaces in name");
  // Per triangle: the quad (before any usemtl) uses the default, then one each.
  EXPECT_EQ(obj.tri_material,
            (std::vector<std::uint32_t>{MeshData::kDefaultMaterial, MeshData::kDefaultMaterial, 0, 1, 2, 3, 4}));
  EXPECT_TRUE(obj.unknown_materials.empty());
}

TEST(SceneMeshObj, UnknownUsemtlUsesDefaultMaterial) {
  const MeshData obj = load_text("unknown_mtl", std::string(test::small_obj()) + "usemtl nothing\nf 1 2 3\n");
  EXPECT_EQ(obj.tri_material.back(), MeshData::kDefaultMaterial);
  EXPECT_EQ(obj.unknown_materials, std::vector<std::string>{"nothing"});
}

TEST(SceneMeshObj, MtlErrorsNameFileLineAndMaterial) {
  const std::string obj = std::string("mtllib bad.mtl\n") + test::small_obj();
  EXPECT_EQ(load_error("mtl_kd", obj, "bad.mtl", "newmtl red\nKd 1.5 0 0\n"),
            "bad.mtl: line 2: material 'red': Kd 1.5 is out of range [0, 1]");
  EXPECT_THAT(load_error("mtl_ns", obj, "bad.mtl", "newmtl red\nNs -1\n"),
              HasSubstr("bad.mtl: line 2: material 'red': Ns -1 is out of range [0, 3.4028235e+38]"));
  EXPECT_THAT(load_error("mtl_d", obj, "bad.mtl", "newmtl red\nd 2\n"), HasSubstr("material 'red': d 2"));
  EXPECT_THAT(load_error("mtl_tr", obj, "bad.mtl", "newmtl red\nTr -0.5\n"), HasSubstr("Tr -0.5"));
  EXPECT_THAT(load_error("mtl_nan", obj, "bad.mtl", "newmtl red\nKs nan\n"), HasSubstr("Ks nan is out of range"));
  EXPECT_THAT(load_error("mtl_tiny", obj, "bad.mtl", "newmtl red\nKd 0.5 1e-40 0.5\n"),
              HasSubstr("bad.mtl: line 2: material 'red': Kd 1e-40 underflows in float"));
  EXPECT_THAT(load_error("mtl_ns_big", obj, "bad.mtl", "newmtl red\nNs 1e39\n"),
              HasSubstr("Ns 1e+39 is out of range [0, 3.4028235e+38]"));
  EXPECT_THAT(load_error("mtl_word", obj, "bad.mtl", "newmtl red\nKa 0.1 x 0.3\n"),
              HasSubstr("line 2: material 'red': Ka 'x' is not a number"));
  EXPECT_THAT(load_error("mtl_two", obj, "bad.mtl", "newmtl red\nKa 0.1 0.3\n"), HasSubstr("needs 1 or 3 numbers"));
  EXPECT_THAT(load_error("mtl_before", obj, "bad.mtl", "Kd 0.5 0.5 0.5\n"),
              HasSubstr("bad.mtl: line 1: 'Kd' before any 'newmtl'"));
  EXPECT_THAT(load_error("mtl_twice", obj, "bad.mtl", "newmtl a\nnewmtl a\n"),
              HasSubstr("line 2: material 'a' is defined twice"));
  EXPECT_THAT(load_error("mtl_spectral", obj, "bad.mtl", "newmtl a\nKd spectral x.rfl\n"), HasSubstr("not supported"));
}

TEST(SceneMeshObj, MissingMtlFileIsAnError) {
  EXPECT_EQ(load_error("no_mtl", std::string(test::small_obj()) + "mtllib gone.mtl\n"),
            "no_mtl.obj: line 6: mtllib 'gone.mtl': material file not found");
}

TEST(SceneMeshObj, MalformedObjNamesFileAndLine) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_EQ(load_error("oob", tri + "f 1 2 4\n"),
            "oob.obj: line 4: face refers to vertex 4 but only 3 are defined before it");
  EXPECT_THAT(load_error("neg", tri + "f -1 -2 -4\n"), HasSubstr("neg.obj: line 4: face vertex '-4'"));
  EXPECT_THAT(load_error("zero", tri + "f 0 1 2\n"), HasSubstr("line 4: face vertex '0': index 0 is invalid"));
  EXPECT_THAT(load_error("short", tri + "f 1 2\n"), HasSubstr("line 4: face has 2 vertices"));
  EXPECT_THAT(load_error("bare", tri + "f\n"), HasSubstr("line 4: face has 0 vertices"));
  EXPECT_THAT(load_error("word", tri + "f 1 two 3\n"), HasSubstr("'two' is not an integer index"));
  EXPECT_THAT(load_error("slashes", tri + "f 1/1/1/1 2 3\n"), HasSubstr("'1/1/1/1' is malformed"));
  EXPECT_THAT(load_error("trailing", tri + "f 1/ 2 3\n"), HasSubstr("'1/' is malformed"));
  EXPECT_THAT(load_error("vt_oob", tri + "f 1/1 2/1 3/1\n"), HasSubstr("refers to texture coordinate 1"));
  EXPECT_THAT(load_error("vn_oob", tri + "vn 0 0 1\nf 1//1 2//2 3//1\n"),
              HasSubstr("line 5: face refers to normal 2 but only 1 are defined before it"));
  EXPECT_THAT(load_error("nan", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"),
              HasSubstr("nan.obj: line 2: 'v' value 'nan' is not a finite float"));
  EXPECT_THAT(load_error("inf", "v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n"), HasSubstr("'1e39' is not a finite float"));
  EXPECT_THAT(load_error("text", "v 0 0 0\nv 1 0 zero\n"), HasSubstr("line 2: 'v' value 'zero' is not a number"));
  EXPECT_THAT(load_error("few", "v 0 0\n"), HasSubstr("line 1: 'v' needs 3 to 7 numbers, got 2"));
  EXPECT_THAT(load_error("vn_nan", tri + "vn 0 inf 1\nf 1 2 3\n"), HasSubstr("line 4: 'vn' value 'inf'"));
  EXPECT_THAT(load_error("vn_two", tri + "vn 0 1\n"), HasSubstr("'vn' needs 3 numbers, got 2"));
  EXPECT_EQ(load_error("empty", ""), "empty.obj: contains no faces");
  EXPECT_EQ(load_error("points", tri + "p 1 2 3\nl 1 2\n"), "points.obj: contains no faces");
}

TEST(SceneMeshObj, MissingFile) {
  const fs::path dir = test::test_scratch();
  EXPECT_EQ(error_of([&] { load_obj(dir / "nothing.obj", "nothing.obj"); }), "nothing.obj: mesh file not found");
  EXPECT_EQ(error_of([&] { load_obj(dir, "dir.obj"); }), "dir.obj: is a directory, not a mesh file");
}

TEST(SceneMeshObj, ForwardReferencesAreRejected) {
  EXPECT_EQ(load_error("forward", "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"),
            "forward.obj: line 1: face refers to vertex 1 but only 0 are defined before it");
}

// Random OBJ-like text built from real OBJ tokens: the loader must either
// throw SceneError or produce in-range triangles, one per face corner beyond
// the second, and one position per `v` line (counted here from the text).
TEST(SceneMeshObj, RandomTextNeverCrashesOrMiscounts) {
  const char* corners[] = {"1", "2", "3", "-1", "-2", "1//1", "2//1", "-1//-1", "3//-1"};
  const char* words[] = {"v",      "vn", "vt", "f", "1",   "0.5", "1e3", "x", "1/1", "1//1", "3/1/1", "#",
                         "usemtl", "g",  "s",  "o", "nan", "/",   "-4",  "0", "1/",  "//1",  "+1",    "1e99"};
  const fs::path dir = test::test_scratch();
  std::uint32_t state = 12345;
  auto next = [&] { return state = state * 1664525u + 1013904223u; };
  int loaded = 0;
  for (int round = 0; round < 500; ++round) {
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n";
    const int lines = 1 + next() % 12;
    for (int l = 0; l < lines; ++l) {
      if (next() % 4) { // mostly plausible faces, sometimes arbitrary words
        text += "f";
        for (int w = 3 + next() % 3; w > 0; --w)
          text += std::string(" ") + corners[next() % std::size(corners)];
      } else {
        text += words[next() % std::size(words)];
        for (int w = next() % 6; w > 0; --w)
          text += std::string(" ") + words[4 + next() % (std::size(words) - 4)];
      }
      text += next() % 5 ? "\n" : "\r\n";
    }
    const fs::path file = write_file(dir / "r.obj", text);
    try {
      const MeshData obj = load_obj(file, "r.obj");
      const Mesh m = build_mesh(obj, NormalSource::file_or_area);
      for (const glm::uvec3& t : m.triangles)
        ASSERT_LT(std::max({t[0], t[1], t[2]}), m.positions.size()) << text;
      std::size_t positions = 0, triangles = 0;
      std::istringstream lines(text);
      for (std::string line; std::getline(lines, line);) {
        std::istringstream words(line);
        std::string key, word;
        words >> key;
        std::size_t n = 0;
        while (words >> word)
          ++n;
        positions += key == "v";
        triangles += key == "f" ? n - 2 : 0;
      }
      ASSERT_EQ(obj.positions.size(), positions) << text;
      ASSERT_EQ(obj.triangles.size(), triangles) << text;
      ++loaded;
    } catch (const SceneError& e) {
      ASSERT_THAT(e.what(), StartsWith("r.obj: ")) << text;
    }
  }
  EXPECT_GT(loaded, 50);
}

// ---------------------------------------------------------------- assimp test models

void require_assimp() {
  if (!fs::exists(assimp / "OBJ"))
    GTEST_SKIP() << "assimp-testmodels not installed";
}

TEST(SceneMeshObj, AssimpInvalidModelsAreRejected) {
  require_assimp();
  EXPECT_EQ(error_of([] { load_obj(assimp / "invalid/malformed.obj", "malformed.obj"); }),
            "malformed.obj: line 23: face refers to vertex 12 but only 8 are defined before it");
  EXPECT_EQ(error_of([] { load_obj(assimp / "invalid/malformed2.obj", "malformed2.obj"); }),
            "malformed2.obj: line 23: face has 0 vertices (a face needs at least 3)");
  EXPECT_EQ(error_of([] { load_obj(assimp / "invalid/empty.obj", "empty.obj"); }), "empty.obj: contains no faces");
}

TEST(SceneMeshObj, AssimpBoxAndSpider) {
  require_assimp();
  const MeshData box = load_obj(assimp / "OBJ/box.obj", "box.obj");
  EXPECT_EQ(box.faces, 6u);
  EXPECT_EQ(box.triangles.size(), 12u);
  EXPECT_EQ(box.unknown_materials, std::vector<std::string>{"Default"}); // usemtl without mtllib
  const MeshData spider = load_obj(assimp / "OBJ/spider.obj", "spider.obj");
  EXPECT_EQ(spider.materials.size(), 5u);
  EXPECT_EQ(spider.materials[0].name, "spider.obj:Skin");
  EXPECT_FLOAT_EQ(spider.materials[0].kd.x, 0.827451f);
  EXPECT_TRUE(spider.unknown_materials.empty());
  const MeshData spaces = load_obj(assimp / "OBJ/space_in_material_name.obj", "space.obj");
  ASSERT_EQ(spaces.materials.size(), 1u);
  EXPECT_EQ(spaces.materials[0].name, "space.obj:Hard Shiny Plastic White");
  EXPECT_EQ(spaces.tri_material.back(), 0u);
}

TEST(SceneMeshObj, AssimpLongFace) {
  require_assimp();
  const MeshData obj = load_obj(assimp / "OBJ/box_longline.obj", "box_longline.obj");
  // A 936-corner face (fan: 934 triangles) and five quads.
  EXPECT_EQ(obj.triangles.size(), 934u + 10u);
}

TEST(SceneMeshObj, AssimpObjModelsLoadOrFailCleanly) {
  require_assimp();
  int loaded = 0, rejected = 0;
  for (const auto& entry : fs::directory_iterator(assimp / "OBJ")) {
    if (entry.path().extension() != ".obj")
      continue;
    const std::string name = entry.path().filename().string();
    try {
      const MeshData obj = load_obj(entry.path(), name);
      const Mesh m = build_mesh(obj, NormalSource::file_or_area);
      EXPECT_FALSE(m.triangles.empty()) << name;
      for (const glm::uvec3& t : m.triangles)
        ASSERT_LT(std::max({t[0], t[1], t[2]}), m.positions.size()) << name;
      ++loaded;
    } catch (const SceneError& e) {
      EXPECT_THAT(e.what(), HasSubstr(name)) << "the message names the file";
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
      ++rejected;
    }
  }
  EXPECT_GE(loaded, 10);
  EXPECT_GE(rejected, 3); // UTF-16, points only, lines only, "3.1+e2"
}

TEST(SceneMeshObj, AssimpBrokenNumbersAndEncodings) {
  require_assimp();
  EXPECT_THAT(error_of([] { load_obj(assimp / "OBJ/number_formats.obj", "nf.obj"); }),
              HasSubstr("nf.obj: line 11: 'v' value '3.1+e2' is not a number"));
  EXPECT_EQ(error_of([] { load_obj(assimp / "OBJ/box_UTF16BE.obj", "utf16.obj"); }),
            "utf16.obj: is UTF-16 text (it starts with that byte-order mark); save it as UTF-8");
  EXPECT_EQ(error_of([] { load_obj(assimp / "OBJ/testpoints.obj", "pts.obj"); }), "pts.obj: contains no faces");
}

// ---------------------------------------------------------------- shared models

TEST(SceneMeshObj, SharedModelsLoadWithExpectedTriangleCounts) {
  // Counts from the files themselves: sum over faces of (corners - 2).
  const std::map<std::string, std::size_t> expected = {
      {"beast.obj", 64618},     {"cow.obj", 5804},    {"fandisk.obj", 12946}, {"homer.obj", 12000},
      {"nefertiti.obj", 99938}, {"ogre.obj", 124008}, {"spot.obj", 5856},     {"stanford-bunny.obj", 69451},
      {"suzanne.obj", 968},     {"teapot.obj", 6320}};
  if (!fs::exists(test::models_dir()))
    GTEST_SKIP() << "no ../shared/models";
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(test::models_dir())) {
    if (entry.path().extension() != ".obj")
      continue;
    const std::string name = entry.path().filename().string();
    const MeshData obj = load_obj(entry.path(), name);
    const Mesh m = build_mesh(obj, NormalSource::file_or_area);
    if (const auto it = expected.find(name); it != expected.end()) {
      EXPECT_EQ(m.triangles.size(), it->second) << name;
    }
    EXPECT_GT(m.triangles.size(), obj.faces - 1) << name; // at least one triangle per face
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

TEST(SceneMeshObj, SuzanneUsesItsFileNormals) {
  if (!test::have_model("suzanne.obj"))
    GTEST_SKIP() << "no suzanne.obj";
  const MeshData obj = load_obj(test::models_dir() / "suzanne.obj", "suzanne.obj");
  EXPECT_TRUE(obj.all_corners_have_normals());
  EXPECT_EQ(obj.faces, 500u);
  const Mesh m = build_mesh(obj, NormalSource::file_or_area);
  EXPECT_EQ(m.positions.size(), 507u); // each v pairs with one vn
  const Mesh computed = build_mesh(obj, NormalSource::area);
  EXPECT_EQ(computed.positions.size(), 507u);
}

} // namespace
} // namespace clr
