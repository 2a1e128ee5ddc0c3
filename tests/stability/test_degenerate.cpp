// Degenerate input: zero-area, repeated-vertex and collinear triangles render
// nothing and never produce NaN; NaN/Inf in an OBJ is rejected at load; zero
// or unusable normals fall back to the face normal; a zero light direction is
// a load error.
#include "image/image_write.hpp"
#include "scene/scene_error.hpp"
#include "stability_support.hpp"
#include "support/scene_builder.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

namespace clr::test {
namespace {

// Degenerate triangles of every kind, on and off screen, some crossing the
// near plane and some far behind the eye (camera at z = 5 looking at -z).
// `far` is the extent of the collinear triangle reaching behind the eye: up
// to 1e4 it renders nothing (see KnownBug... below for 1e5 and more).
Mesh degenerate_mesh(double far = 1e4) {
  Mesh m;
  m.source = "test:degenerate";
  auto v = [&](double x, double y, double z) {
    m.positions.emplace_back(float(x), float(y), float(z));
    m.normals.emplace_back(0.0f, 0.0f, 1.0f);
    return std::uint32_t(m.positions.size() - 1);
  };
  std::uint32_t a = v(-1, -1, 0), b = v(1, 0.5, 0), c = v(0.2, 1, 0.3);
  m.triangles.push_back({a, a, a}); // one vertex three times
  m.triangles.push_back({a, a, b}); // repeated vertex
  m.triangles.push_back({a, b, b});
  m.triangles.push_back({c, a, c});
  std::uint32_t a2 = v(-1, -1, 0); // distinct indices, same position
  m.triangles.push_back({a, a2, b});
  m.triangles.push_back({v(-1, -1, 0), v(0, 0, 0), v(1, 1, 0)});         // collinear, through sample centres
  m.triangles.push_back({v(-2, 0, 0), v(0, 0, 0), v(2, 0, 0)});          // collinear, horizontal
  m.triangles.push_back({v(0, -2, 0), v(0, 2, 0), v(0, 0.5, 0)});        // collinear, vertical, unordered
  m.triangles.push_back({v(-1, 0.3, -1), v(0, 0.3, 2), v(1, 0.3, 5)});   // collinear in depth
  m.triangles.push_back({v(0, 0, 6), v(0.1, 0.1, 0), v(0.2, 0.2, -6)});  // collinear across the near plane
  m.triangles.push_back({v(-far, 1, -far), v(0, 1, 0), v(far, 1, far)}); // collinear, `far` long, behind the eye
  m.triangles.push_back({v(0.3, 0.3, 0), v(0.3 + 1e-7, 0.3 + 1e-7, 0), v(0.3 + 2e-7, 0.3 + 2e-7, 0)}); // tiny
  m.tri_material.assign(m.triangles.size(), 0);
  return m;
}

TEST(Degenerate, ZeroAreaTrianglesCoverNoSample) {
  Mesh all = degenerate_mesh();
  // Each triangle alone (to name the one that fails), then all of them.
  for (std::size_t t = 0; t <= all.triangles.size(); ++t) {
    Mesh m = all;
    if (t < all.triangles.size())
      m.triangles = {all.triangles[t]};
    Scene s = empty_scene(64, 48);
    add_object(s, m, 0);
    for (Cull cull : {Cull::back, Cull::none}) {
      s.objects[0].cull = cull;
      SceneCoverage c = scene_coverage(s);
      std::string what = (t < all.triangles.size() ? "triangle " + std::to_string(t) : "all") +
                         (cull == Cull::back ? ", cull back" : ", cull none");
      EXPECT_EQ(c.total(), 0u) << what;
      EXPECT_EQ(c.counters.fragments, 0u) << what;
      EXPECT_EQ(c.counters.culled + c.counters.outside + c.counters.clipped, std::uint32_t(m.triangles.size())) << what;
    }
  }
}

// A lit scene with and without degenerate triangles appended to its meshes
// (sharing the meshes' own vertices, and new ones): the image is bit-identical
// and finite, in every shading model (flat and Gouraud light the degenerate
// triangles too, with a zero face normal).
Scene lit_scene(Shading shading, bool with_degenerate) {
  Scene s = empty_scene(80, 60);
  s.camera.eye = {0.5, 1.5, 4};
  Material m;
  m.kd = glm::vec3(0.6f, 0.5f, 0.4f);
  m.ka = glm::vec3(0.2f);
  m.ks = glm::vec3(0.4f);
  m.ns = 30;
  int mat = add_material(s, m);
  Mesh sphere = make_sphere(1.0, 32, 16);
  Mesh plane = make_plane(6, 6);
  if (with_degenerate) {
    Mesh d = degenerate_mesh();
    for (Mesh* target : {&sphere, &plane}) {
      std::uint32_t base = std::uint32_t(target->positions.size());
      target->positions.insert(target->positions.end(), d.positions.begin(), d.positions.end());
      target->normals.insert(target->normals.end(), d.normals.begin(), d.normals.end());
      if (!target->uvs.empty()) // the plane has UVs: one per position
        target->uvs.resize(target->positions.size(), glm::vec2(0.0f));
      for (const glm::uvec3& t : d.triangles)
        target->triangles.push_back(t + glm::uvec3(base));
      for (std::uint32_t i = 0; i + 2 < base; i += 7) { // degenerate ones on the mesh's own vertices
        target->triangles.push_back({i, i, i + 1});
        target->triangles.push_back({i + 2, i + 1, i + 2});
      }
    }
  }
  add_object(s, sphere, mat, glm::translate(glm::dmat4(1.0), {0, 1, 0}), shading);
  add_object(s, plane, mat, glm::dmat4(1.0), shading);
  s.lights.push_back(ambient_light(0.2f));
  s.lights.push_back(point_light({2, 3, 2}, 10.0f));
  s.lights.push_back(directional_light({-1, -2, -1}, 0.4f));
  Light spot;
  spot.type = LightType::spot;
  spot.position = {-1, 3, 1};
  spot.direction = glm::normalize(glm::dvec3(0.3, -1, -0.2));
  spot.cutoff_deg = 30;
  spot.exponent = 2;
  spot.intensity = 8;
  s.lights.push_back(spot);
  return s;
}

// The hardest case for "covers nothing": zero-area triangles lying exactly on
// sample centres (orthographic view, 1 unit = 1 sample, centres at x.5): a
// horizontal and a vertical segment through rows/columns of centres, a
// diagonal through centres, a point triangle on a centre, and a repeated
// vertex pair on centres. Only the zero-area handling (host collapse, setup's
// snapped-area test, and the top-left rule, which never includes all three
// edges of a degenerate triangle) keeps them out.
TEST(Degenerate, ZeroAreaTrianglesOnSampleCentresCoverNothing) {
  Scene s = empty_scene(64, 64);
  s.camera.projection = Projection::orthographic;
  s.camera.ortho_height = 64; // sample x = world x + 32, sample y = 32 - world y
  s.camera.eye = {0, 0, 100};
  s.camera.target = {0, 0, 0};
  s.camera.near = 1;
  s.camera.far = 1000;
  Mesh m;
  m.source = "test:degenerate on centres";
  auto v = [&](double sx, double sy) {
    m.positions.emplace_back(float(sx - 32), float(32 - sy), 0.0f);
    m.normals.emplace_back(0.0f, 0.0f, 1.0f);
    return std::uint32_t(m.positions.size() - 1);
  };
  m.triangles.push_back({v(2.5, 10.5), v(20.5, 10.5), v(40.5, 10.5)});  // horizontal through centres
  m.triangles.push_back({v(40.5, 10.5), v(2.5, 10.5), v(20.5, 10.5)});  // the other winding
  m.triangles.push_back({v(7.5, 2.5), v(7.5, 50.5), v(7.5, 30.5)});     // vertical
  m.triangles.push_back({v(12.5, 12.5), v(44.5, 44.5), v(30.5, 30.5)}); // diagonal through centres
  m.triangles.push_back({v(33.5, 20.5), v(33.5, 20.5), v(33.5, 20.5)}); // a point on a centre
  std::uint32_t a = v(50.5, 5.5), b = v(60.5, 5.5);
  m.triangles.push_back({a, a, b}); // repeated vertex, on centres
  m.triangles.push_back({a, b, b});
  m.tri_material.assign(m.triangles.size(), 0);
  add_object(s, m, 0);
  for (Cull cull : {Cull::back, Cull::none}) {
    s.objects[0].cull = cull;
    SceneCoverage c = scene_coverage(s);
    EXPECT_EQ(c.total(), 0u) << (cull == Cull::back ? "cull back" : "cull none");
  }
}

// Found by this suite (fixed in c77d608/c8cf0e1: zero-area triangles are now
// collapsed at upload): an exactly collinear triangle whose vertices reach
// 1e5 units in front of and behind the eye, crossing the near plane, covered
// a few samples. The float vertex transform breaks the exact collinearity,
// and clip.clh then cuts the edge between the two far vertices (|X| ~ 3e7,
// ulp 4) in float: the new vertex at w = near landed tens of samples off the
// line, and the clipped polygon was no longer degenerate.
TEST(Degenerate, CollinearTriangleFarAcrossTheNearPlaneCoversNothing) {
  for (double far : {1e5, 1e6})
    for (double y : {0.1, 1.0}) {
      Mesh m;
      m.source = "test:collinear";
      m.positions = {glm::vec3(-far, y, -far), glm::vec3(0, y, 0), glm::vec3(far, y, far)};
      m.normals.assign(3, glm::vec3(0, 0, 1));
      m.triangles = {{0, 1, 2}};
      m.tri_material = {0};
      Scene s = empty_scene(64, 48);
      add_object(s, m, 0);
      s.objects[0].cull = Cull::none;
      SceneCoverage c = scene_coverage(s);
      EXPECT_EQ(c.total(), 0u) << "collinear triangle (vertices at +-" << far << ", y = " << y
                               << ") across the near plane covers samples";
    }
}

TEST(Degenerate, ZeroAreaTrianglesLeaveTheImageUnchangedAndFinite) {
  for (Shading shading : {Shading::phong, Shading::gouraud, Shading::flat})
    for (Cull cull : {Cull::back, Cull::none}) {
      Scene clean = lit_scene(shading, false), dirty = lit_scene(shading, true);
      for (Scene* s : {&clean, &dirty})
        for (Object& o : s->objects)
          o.cull = cull;
      RenderResult a = render_float(clean), b = render_float(dirty);
      std::string what = "shading " + std::to_string(int(shading)) + " cull " + std::to_string(int(cull));
      EXPECT_EQ(count_non_finite(b.rgb), 0u) << what;
      ASSERT_EQ(a.rgb.size(), b.rgb.size());
      std::size_t differ = 0;
      for (std::size_t i = 0; i < a.rgb.size(); ++i)
        differ += a.rgb[i] != b.rgb[i];
      EXPECT_EQ(differ, 0u) << what << ": degenerate triangles changed the image";
      // Every AOV too (normals, depth, ids of the visible triangles).
      if (shading == Shading::phong && cull == Cull::none)
        for (const char* aov : {"normal", "depth", "diffuse", "specular"}) {
          RenderResult aa = render_float(clean, aov), bb = render_float(dirty, aov);
          EXPECT_EQ(count_non_finite(bb.rgb), 0u) << aov;
          EXPECT_EQ(aa.rgb, bb.rgb) << aov;
        }
    }
}

// ---- through scene files: load_scene_file on scratch JSON + OBJ files

std::string scene_json(const std::string& objects, const std::string& extra_lights = "") {
  return R"({
  "format": "clraster-scene/1",
  "image": { "width": 64, "height": 48, "background": 0.05 },
  "camera": { "eye": [0.3, 0.4, 3], "target": [0, 0, 0], "fov_y": 50 },
  "materials": { "m": { "kd": [0.7, 0.6, 0.5], "ka": 0.3, "ks": 0 } },
  "lights": [ { "type": "ambient", "color": 0.1 },
              { "type": "directional", "direction": [-0.4, -0.5, -1], "intensity": 0.9 })" +
         extra_lights + R"( ],
  "objects": [ )" +
         objects + R"( ],
  "render": { "transparency": { "method": "none" } }
})";
}

const char* kQuadObj = "v -1 -1 0\nv 1 -1 0.3\nv 1 1 0\nv -1 1 -0.3\n";

TEST(Degenerate, ObjDegenerateFacesRenderNothingAndNoNaNInTheExr) {
  auto dir = stability_scratch();
  // Quad (two faces) plus degenerate faces on the same and on collinear vertices.
  write_text(dir / "clean.obj", std::string(kQuadObj) + "f 1 2 3\nf 1 3 4\n");
  write_text(dir / "dirty.obj", std::string(kQuadObj) + "v 0 0 0\nv 0.5 0.5 0\nf 1 2 3\nf 1 3 4\nf 1 1 2\nf 3 3 3\n"
                                                        "f 1 5 3\nf 5 6 3\nf 2 2 4\n");
  write_text(dir / "clean.json", scene_json(R"({ "mesh": "clean.obj", "material": "m" })"));
  write_text(dir / "dirty.json", scene_json(R"({ "mesh": "dirty.obj", "material": "m" })"));
  Scene clean = load_scene_file(dir / "clean.json"), dirty = load_scene_file(dir / "dirty.json");
  ASSERT_EQ(dirty.objects[0].mesh->triangles.size(), 7u); // zero-area faces are kept
  // Computed (area) normals skip the zero-area faces: the same normals.
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(clean.objects[0].mesh->normals[i], dirty.objects[0].mesh->normals[i]);
  RenderResult a = render_float(clean), b = render_float(dirty);
  EXPECT_EQ(count_non_finite(b.rgb), 0u);
  EXPECT_EQ(a.rgb, b.rgb);
  // The written EXR through the CLI: same values, no NaN.
  std::string cmd = "\"" + clraster_binary().string() + "\" render \"" + (dir / "dirty.json").string() + "\" -o \"" +
                    (dir / "dirty.exr").string() + "\" > /dev/null";
  ASSERT_EQ(run_command(cmd), 0) << cmd;
  FloatImage exr = read_image(dir / "dirty.exr");
  EXPECT_EQ(count_non_finite(exr.pixels), 0u);
  EXPECT_EQ(exr.pixels, a.rgb);
}

TEST(Degenerate, NanOrInfInAnObjVertexIsRejectedAtLoad) {
  auto dir = stability_scratch();
  write_text(dir / "s.json", scene_json(R"({ "mesh": "bad.obj" })"));
  const char* bad_values[] = {"nan", "NaN", "-nan", "inf", "-inf", "Infinity", "1e39", "-3e38e", "0x1p3", "1e-50000"};
  for (const char* bad : bad_values)
    for (int component = 0; component < 3; ++component) {
      std::string v[3] = {"0.5", "0.25", "0"};
      v[component] = bad;
      write_text(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nv " + v[0] + " " + v[1] + " " + v[2] + "\nf 1 2 3\n");
      std::string msg;
      try {
        Scene s = load_scene_file(dir / "s.json");
        // Accepted only if it is an ordinary finite number after all.
        for (const glm::vec3& p : s.objects[0].mesh->positions)
          for (int k = 0; k < 3; ++k)
            EXPECT_TRUE(std::isfinite(p[k])) << "'" << bad << "' loaded as a non-finite coordinate";
        msg = "<accepted>";
      } catch (const SceneError& e) {
        msg = e.what();
      }
      if (std::string(bad) == "1e-50000") // underflows to 0: harmless, either way is fine
        continue;
      EXPECT_NE(msg.find("bad.obj: line 3"), std::string::npos) << "'" << bad << "': " << msg;
    }
  // A NaN normal is rejected the same way (there is nothing to fall back from).
  write_text(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn nan 0 1\nf 1//1 2//1 3//1\n");
  try {
    load_scene_file(dir / "s.json");
    ADD_FAILURE() << "vn nan accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("line 4"), std::string::npos) << e.what();
  }
}

// Zero-length file normals ("vn 0 0 0", "vn 0 -0 0") stay (0, 0, 0) at load
// and the renderer shades with the face normal instead: with a directional
// light and no specular term, the Phong image of the quad equals the
// flat-shaded one (one face-normal evaluation per triangle) to float rounding
// (1e-5: face normals from float vs double cross products), and the normal
// AOV is the face normal. Tiny but non-zero normals (1e-30) are real
// directions: renormalised in double at load to unit length, finite.
struct NormalCase {
  Scene smooth, flat;
};

NormalCase zero_normal_scenes(const std::filesystem::path& dir, const std::string& vn, const std::string& shading) {
  write_text(dir / "q.obj", std::string(kQuadObj) + vn + "f 1//1 2//1 3//1\nf 1//1 3//1 4//1\n");
  write_text(dir / "smooth.json",
             scene_json(R"({ "mesh": "q.obj", "material": "m", "normals": "mesh", "shading": ")" + shading + "\" }"));
  write_text(dir / "flat.json", scene_json(R"({ "mesh": "q.obj", "material": "m", "shading": "flat" })"));
  return {load_scene_file(dir / "smooth.json"), load_scene_file(dir / "flat.json")};
}

float max_difference(const RenderResult& a, const RenderResult& b) {
  float worst = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i)
    worst = std::max(worst, std::abs(a.rgb[i] - b.rgb[i]));
  return worst;
}

TEST(Degenerate, ZeroLengthNormalsFallBackToTheFaceNormal) {
  auto dir = stability_scratch();
  for (const char* vn : {"vn 0 0 0\n", "vn 0 -0 0\n", "vn 0e5 0.0e-3 -0\n"}) {
    NormalCase c = zero_normal_scenes(dir, vn, "phong");
    for (const glm::vec3& n : c.smooth.objects[0].mesh->normals)
      ASSERT_EQ(n, glm::vec3(0.0f)) << vn;
    RenderResult a = render_float(c.smooth), b = render_float(c.flat);
    ASSERT_EQ(count_non_finite(a.rgb), 0u) << vn;
    int lit = 0;
    for (float v : b.rgb)
      lit += v > 0.2f;
    EXPECT_GT(lit, 500) << vn;
    EXPECT_LT(max_difference(a, b), 1e-5f) << vn;
    EXPECT_LT(max_difference(render_float(c.smooth, "normal"), render_float(c.flat, "normal")), 1e-5f) << vn;
  }
}

// Found by this suite (fixed in c77d608: Gouraud falls back to face normals):
// Gouraud lit each vertex with its own normal and had no face normal to fall
// back to, so a zero vertex normal gave n.l = 0 (ambient only, 0.53 off here)
// instead of the face-normal shading that Phong and docs/aov.md promise.
TEST(Degenerate, ZeroLengthNormalsFallBackToTheFaceNormalInGouraud) {
  auto dir = stability_scratch();
  NormalCase c = zero_normal_scenes(dir, "vn 0 0 0\n", "gouraud");
  RenderResult a = render_float(c.smooth), b = render_float(c.flat);
  ASSERT_EQ(count_non_finite(a.rgb), 0u);
  EXPECT_LT(max_difference(a, b), 1e-5f) << "Gouraud with zero vertex normals vs face-normal shading";
}

TEST(Degenerate, TinyNormalsAreRenormalisedAtLoad) {
  auto dir = stability_scratch();
  for (const char* vn : {"vn 1e-30 1e-30 0\n", "vn 1e-45 0 0\n", "vn 3e38 3e38 -3e38\n"}) {
    NormalCase c = zero_normal_scenes(dir, vn, "phong");
    for (const glm::vec3& n : c.smooth.objects[0].mesh->normals)
      ASSERT_NEAR(glm::length(n), 1.0f, 1e-6f) << vn;
    EXPECT_EQ(count_non_finite(render_float(c.smooth).rgb), 0u) << vn;
  }
}

TEST(Degenerate, ZeroLengthLightDirectionIsALoadError) {
  auto dir = stability_scratch();
  const char* lights[] = {
      R"(, { "type": "directional", "direction": [0, 0, 0] })",
      R"(, { "type": "directional", "direction": [0, -0, 0.0] })",
      R"(, { "type": "spot", "position": [0, 2, 0], "direction": [0, 0, 0], "cutoff": 30 })",
  };
  for (const char* l : lights) {
    write_text(dir / "s.json", scene_json(R"({ "primitive": "sphere" })", l));
    std::string msg;
    try {
      load_scene_file(dir / "s.json");
      msg = "<accepted>";
    } catch (const SceneError& e) {
      msg = e.what();
    }
    EXPECT_NE(msg.find("lights[2].direction: has zero length"), std::string::npos) << l << ": " << msg;
  }
  // Tiny and huge (but non-zero, finite) directions normalise to unit vectors.
  for (const char* l : {R"(, { "type": "directional", "direction": [1e-300, -1e-300, 0] })",
                        R"(, { "type": "directional", "direction": [5e-324, 0, 0] })",
                        R"(, { "type": "directional", "direction": [1e300, 1e300, -1e300] })"}) {
    write_text(dir / "s.json", scene_json(R"({ "primitive": "sphere" })", l));
    Scene s = load_scene_file(dir / "s.json");
    EXPECT_NEAR(glm::length(s.lights[2].direction), 1.0, 1e-12) << l;
    RenderResult r = render_float(s);
    EXPECT_EQ(count_non_finite(r.rgb), 0u) << l;
  }
}

} // namespace
} // namespace clr::test
