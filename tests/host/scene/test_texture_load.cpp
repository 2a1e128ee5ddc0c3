// Texture maps in scene files and MTL files (docs/scene-format-extensions.md,
// "Textures"): the keys, the files they name (read with OpenImageIO, sRGB
// decode of 8-bit colour maps, the mip pyramid) and every fault one line
// naming the scene file, the key and the texture file.
#include "image/image_write.hpp"
#include "scene/mesh_data.hpp"
#include "scene/mesh_mtl.hpp"
#include "scene/mesh_obj.hpp"
#include "scene/texture_load.hpp"

#include "scene_test_util.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace clr {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::error_of;
using test::write_file;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// Writes a w x h image of `channels` 8-bit (or float, for .exr) channels, every value `value`.
fs::path write_image(const fs::path& path, int w, int h, int channels, float value) {
  fs::create_directories(path.parent_path());
  const std::vector<float> px(std::size_t(w) * h * channels, value);
  clr::write_image(path, w, h, channels, px.data()); // 8-bit round(255 v) for .png, float for .exr
  return path;
}

json textured_scene(const json& material) {
  json doc = test::minimal_scene();
  doc["materials"] = {{"floor", material}};
  doc["objects"] = json::array({{{"primitive", "plane"}, {"material", "floor"}}});
  return doc;
}

TEST(TextureLoad, SceneKeysLoadTheirFilesRelativeToTheSceneFile) {
  const fs::path dir = test::test_scratch();
  write_image(dir / "tex/kd.png", 4, 2, 3, 128.0f / 255.0f);
  write_image(dir / "tex/d.png", 4, 2, 1, 128.0f / 255.0f);
  const Scene s = test::load_json(textured_scene({{"map_kd", "tex/kd.png"},
                                                  {"map_ks", "tex/kd.png"},
                                                  {"map_d", "tex/d.png"},
                                                  {"wrap", "mirror"},
                                                  {"texture_filter", "anisotropic"},
                                                  {"anisotropy", 4}}),
                                  dir);
  const MaterialMaps& m = s.materials.at(0).maps;
  ASSERT_TRUE(m.kd && m.ks && m.d);
  EXPECT_FALSE(m.ke);
  EXPECT_EQ(m.kd, m.ks); // one file, read once
  EXPECT_EQ(m.wrap, TextureWrap::mirror);
  EXPECT_EQ(m.filter, TextureFilter::anisotropic);
  EXPECT_EQ(m.anisotropy, 4);
  // 8-bit colour maps are sRGB-decoded; map_d stays linear and fills alpha.
  EXPECT_NEAR(m.kd->levels[0].texels[0].x, srgb_to_linear(128.0 / 255.0), 1e-6);
  EXPECT_NEAR(srgb_to_linear(128.0 / 255.0), 0.2158605, 1e-6);
  EXPECT_NEAR(m.d->levels[0].texels[0].w, 128.0 / 255.0, 1e-6);
  EXPECT_EQ(m.kd->levels.size(), 3u);    // 4x2, 2x1, 1x1
  EXPECT_TRUE(s.objects[0].transparent); // map_d: blended by the transparency method
  EXPECT_NE(std::find(s.source_files.begin(), s.source_files.end(), dir / "tex/kd.png"), s.source_files.end());
}

// An MTL has no alpha-mode statement: its map_d blends, and a mesh object's
// `alpha_mode` (with `alpha_cutoff`) makes the file's materials cut-outs (or
// opaque) for that object only; another object of the same file keeps them.
TEST(TextureLoad, MeshObjectAlphaModeMakesAnMtlMapDACutOut) {
  const fs::path dir = test::test_scratch();
  write_image(dir / "leaf.png", 4, 4, 1, 0.75f);
  write_file(dir / "leaf.mtl", "newmtl leaf\nKd 0.2 0.6 0.1\nmap_d leaf.png\nnewmtl bark\nKd 0.4 0.3 0.2\n");
  write_file(dir / "leaf.obj", "mtllib leaf.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                               "usemtl leaf\nf 1/1 2/2 3/3\nusemtl bark\nf 2/2 4/1 3/3\n");
  json doc = test::minimal_scene();
  doc["objects"] = json::array({{{"mesh", "leaf.obj"}, {"alpha_mode", "mask"}, {"alpha_cutoff", 0.6}},
                                {{"mesh", "leaf.obj"}},
                                {{"mesh", "leaf.obj"}, {"alpha_mode", "mask"}, {"alpha_cutoff", 0.6}},
                                {{"mesh", "leaf.obj"}, {"alpha_mode", "opaque"}}});
  const Scene s = test::load_json(doc, dir);
  ASSERT_EQ(s.objects.size(), 4u);
  const Material& masked = s.materials.at(s.objects[0].material_of(0));
  EXPECT_EQ(masked.alpha_mode, AlphaMode::mask);
  EXPECT_FLOAT_EQ(masked.alpha_cutoff, 0.6f);
  EXPECT_TRUE(masked.maps.d);
  EXPECT_THAT(masked.name, HasSubstr("leaf [alpha_mode mask]"));
  EXPECT_EQ(s.materials.at(s.objects[0].material_of(1)).alpha_mode, AlphaMode::mask); // every file material
  EXPECT_FALSE(s.objects[0].transparent);                                             // a cut-out is drawn opaque
  EXPECT_TRUE(s.objects[0].casts_shadows);
  // The same file without the key: its map_d blends.
  EXPECT_EQ(s.materials.at(s.objects[1].material_of(0)).alpha_mode, AlphaMode::blend);
  EXPECT_TRUE(s.objects[1].transparent);
  // One set of copies per file and mode; the geometry is shared.
  EXPECT_EQ(s.objects[2].mesh, s.objects[0].mesh);
  EXPECT_EQ(s.objects[0].mesh->positions, s.objects[1].mesh->positions);
  EXPECT_EQ(s.materials.at(s.objects[3].material_of(0)).alpha_mode, AlphaMode::opaque);
  EXPECT_FALSE(s.objects[3].transparent);
  // Errors name the key.
  auto error = [&](const json& object) {
    json d = test::minimal_scene();
    d["materials"] = {{"red", {{"kd", 0.5}}}};
    d["objects"] = json::array({object});
    return error_of([&] { test::load_json(d, dir); });
  };
  EXPECT_THAT(error({{"mesh", "leaf.obj"}, {"alpha_cutoff", 0.5}}),
              StartsWith("test.json: objects[0].alpha_cutoff: alpha_cutoff needs alpha_mode \"mask\""));
  EXPECT_THAT(error({{"mesh", "leaf.obj"}, {"alpha_mode", "opaque"}, {"alpha_cutoff", 0.5}}),
              StartsWith("test.json: objects[0].alpha_cutoff: alpha_cutoff needs alpha_mode \"mask\""));
  EXPECT_THAT(error({{"mesh", "leaf.obj"}, {"alpha_mode", "cutout"}}), StartsWith("test.json: objects[0].alpha_mode:"));
  EXPECT_THAT(error({{"mesh", "leaf.obj"}, {"alpha_mode", "mask"}, {"alpha_cutoff", 0}}),
              HasSubstr("objects[0].alpha_cutoff: 0 is out of range (0, 1]"));
  EXPECT_THAT(error({{"mesh", "leaf.obj"}, {"material", "red"}, {"alpha_mode", "mask"}}),
              StartsWith("test.json: objects[0].alpha_mode: applies to the mesh file's own materials"));
  EXPECT_THAT(error({{"primitive", "plane"}, {"alpha_mode", "mask"}}),
              StartsWith("test.json: objects[0].alpha_mode: applies only to mesh objects"));
}

TEST(TextureLoad, FloatFilesAreLinearAndRenderKeysSetTheDefault) {
  const fs::path dir = test::test_scratch();
  write_image(dir / "kd.exr", 2, 2, 4, 0.5f);
  json doc = textured_scene({{"map_kd", "kd.exr"}});
  doc["render"] = {{"texture_filter", "nearest"}, {"anisotropy", 2}};
  const Scene s = test::load_json(doc, dir);
  EXPECT_FLOAT_EQ(s.materials.at(0).maps.kd->levels[0].texels[3].x, 0.5f);
  EXPECT_FALSE(s.materials.at(0).maps.filter);
  EXPECT_EQ(s.render.texture_filter, TextureFilter::nearest);
  EXPECT_EQ(s.render.anisotropy, 2);
}

TEST(TextureLoad, MipPyramidIsABoxFilterThatKeepsOddEdges) {
  TextureImage::Level base{3, 1, {glm::vec4(0), glm::vec4(3), glm::vec4(6)}};
  const std::vector<TextureImage::Level> p = build_mip_pyramid(base);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[1].width, 1);
  EXPECT_EQ(p[1].height, 1);
  EXPECT_FLOAT_EQ(p[1].texels[0].x, 3.0f); // all three texels, not the first two
  TextureImage::Level four{2, 2, {glm::vec4(1), glm::vec4(2), glm::vec4(3), glm::vec4(6)}};
  EXPECT_FLOAT_EQ(build_mip_pyramid(four)[1].texels[0].y, 3.0f);
}

TEST(TextureLoad, BadFilesAndValuesNameSceneKeyAndFile) {
  const fs::path dir = test::test_scratch();
  write_file(dir / "empty.png", "");
  write_file(dir / "corrupt.png", "\x89PNG\r\n\x1a\nthis is not a png");
  write_image(dir / "huge.png", kMaxTextureSide + 1, 1, 1, 0.0f);
  fs::create_directories(dir / "folder.png");
  auto error = [&](const json& material) { return error_of([&] { test::load_json(textured_scene(material), dir); }); };
  EXPECT_THAT(error({{"map_kd", "missing.png"}}), StartsWith("test.json: materials.floor.map_kd: texture '" +
                                                             (dir / "missing.png").string() + "': no such file"));
  EXPECT_THAT(error({{"map_ks", "empty.png"}}), HasSubstr("materials.floor.map_ks: texture"));
  EXPECT_THAT(error({{"map_ks", "empty.png"}}), HasSubstr("the file is empty"));
  EXPECT_THAT(error({{"map_ke", "corrupt.png"}}), HasSubstr("not an image OpenImageIO can read"));
  EXPECT_THAT(error({{"map_d", "huge.png"}}), HasSubstr("8193 x 1 is over the limit of 8192 texels per side"));
  EXPECT_THAT(error({{"map_kd", "folder.png"}}), HasSubstr("not a regular file"));
  EXPECT_THAT(error({{"map_kd", ""}}), HasSubstr("materials.floor.map_kd: empty texture path"));
  EXPECT_THAT(error({{"wrap", "tile"}}), HasSubstr("materials.floor.wrap"));
  EXPECT_THAT(error({{"texture_filter", "cubic"}}), HasSubstr("materials.floor.texture_filter"));
  EXPECT_THAT(error({{"anisotropy", 3}}), HasSubstr("materials.floor.anisotropy: 3 is not one of 2, 4, 8, 16"));
  EXPECT_THAT(error({{"map_bump", "x.png"}}), HasSubstr("map_bump"));
  for (const std::string& e : {error({{"map_kd", "corrupt.png"}}), error({{"map_d", "huge.png"}})})
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(TextureLoad, MtlMapsLoadBesideTheMtlAndObjKeepsTexcoordsPerCorner) {
  const fs::path dir = test::test_scratch();
  write_image(dir / "maps/kd.png", 2, 2, 3, 1.0f);
  write_file(dir / "m.mtl", "newmtl a\nKd 1 1 1\nmap_Kd -clamp on maps/kd.png\nmap_Ke maps/kd.png\n");
  // Two faces sharing an edge whose vt differ: a UV seam.
  write_file(dir / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                            "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
                            "usemtl a\nf 1/1 2/2 3/3\nf 1/5 3/3 4/4\n");
  const MeshData obj = load_obj(dir / "m.obj", "m.obj");
  ASSERT_EQ(obj.materials.size(), 1u);
  const MaterialMaps& maps = obj.materials[0].maps;
  ASSERT_TRUE(maps.kd && maps.ke);
  EXPECT_EQ(maps.wrap, TextureWrap::clamp);
  const Mesh with = build_mesh(obj, NormalSource::angle, true);
  EXPECT_EQ(with.positions.size(), 5u); // vertex 1 split at the seam
  ASSERT_EQ(with.uvs.size(), 5u);
  EXPECT_EQ(with.uvs[with.triangles[1][0]], glm::vec2(0.5f, 0.5f));
  EXPECT_EQ(with.normals[with.triangles[1][0]], with.normals[with.triangles[0][0]]); // smooth across it
  const Mesh without = build_mesh(obj, NormalSource::angle);
  EXPECT_EQ(without.positions.size(), 4u); // untextured scenes keep one vertex per position
  EXPECT_TRUE(without.uvs.empty());
  EXPECT_THAT(error_of([&] { parse_mtl("newmtl a\nmap_Kd -s 2 2 2 x.png\n", "t.mtl", dir); }),
              StartsWith("t.mtl: line 2: material 'a': map_Kd option '-s' is not supported"));
  EXPECT_THAT(error_of([&] { parse_mtl("newmtl a\nmap_d gone.png\n", "t.mtl", dir); }),
              StartsWith("t.mtl: line 2: texture '" + (dir / "gone.png").string() + "': no such file"));
}

} // namespace
} // namespace clr
