// Shading models, interpolation modes, supersampling and AOVs end to end:
// flat is one colour per triangle; Gouraud on one triangle is exactly the
// barycentric mix of its vertex colours (perspective-correct and screen-linear,
// each against its own formula); a half-covered pixel at 4 and 16 samples has
// the exact fraction; every AOV agrees with the reference renderer.
#include "reference/lighting.hpp"
#include "support/reference_compare.hpp"
#include "support/scene_builder.hpp"

#include <gtest/gtest.h>
#include <map>

namespace clr::test {
namespace {

TEST(ShadingModels, FlatGivesOneColourPerTriangle) {
  Scene s = empty_scene(120, 90);
  Material m;
  m.kd = glm::vec3(0.6f, 0.4f, 0.3f);
  m.ks = glm::vec3(0.5f);
  m.ns = 20;
  add_object(s, make_sphere(1.3, 10, 6), add_material(s, m), glm::dmat4(1.0), Shading::flat);
  s.lights.push_back(point_light({2, 2, 3}, 10.0f));
  s.lights.push_back(directional_light({-1, -1, -1}, 0.4f));
  Image color = render(s), ids = render(s, "triangle-id");
  std::map<long, glm::vec3> seen;
  int pixels = 0;
  for (int y = 0; y < color.h; ++y)
    for (int x = 0; x < color.w; ++x) {
      glm::vec3 id = ids.at(x, y);
      long code = std::lround(id.r * 255) + 256 * std::lround(id.g * 255);
      if (code == 0)
        continue;
      ++pixels;
      auto [it, fresh] = seen.emplace(code, color.at(x, y));
      if (!fresh) {
        ASSERT_EQ(it->second, color.at(x, y)) << "triangle " << code - 1 << " at " << x << "," << y;
      }
    }
  EXPECT_GT(seen.size(), 30u);
  EXPECT_GT(pixels, 1000);
}

// A Phong plane of two triangles whose vertex normals are all one tilted unit
// vector (not its face normal): shading takes that normal as it is, without
// barycentric weights (kernels/lib/shade_sample.clh, const_normal); and the
// same plane with a different normal at every corner, which must still be
// interpolated. Both against the reference's interpolated normal, seen from
// the front and (two-sided) from behind, where the normal is flipped. The
// triangles cover whole 16-sample blocks, where the shortcut applies.
// Tolerance as for the sphere in test_render_basics: 2e-4 in linear colour.
TEST(ShadingModels, PlaneWithOneVertexNormalShadesWithIt) {
  for (bool one_normal : {true, false})
    for (bool from_behind : {false, true}) {
      Scene s = empty_scene(96, 72);
      s.camera.eye = {0.4, from_behind ? -2.5 : 2.5, 3.5};
      s.camera.target = {0, 0, 0};
      Material m;
      m.kd = glm::vec3(0.6f, 0.5f, 0.4f);
      m.ka = glm::vec3(0.2f);
      m.ks = glm::vec3(0.5f);
      m.ns = 24;
      Mesh plane = make_plane(4, 4);
      plane.normals.assign(plane.positions.size(), glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f)));
      if (!one_normal)
        for (std::size_t v = 0; v < plane.normals.size(); ++v)
          plane.normals[v] = glm::normalize(glm::vec3(0.4f * float(v % 2) - 0.2f, 1.0f, 0.3f * float(v / 2) - 0.15f));
      add_object(s, plane, add_material(s, m));
      s.objects.back().cull = Cull::none;
      s.lights.push_back(ambient_light(0.1f));
      s.lights.push_back(point_light({1, from_behind ? -2 : 2, 1.5}, 8.0f));
      s.lights.push_back(directional_light({-0.5, from_behind ? 1 : -1, -0.3}, 0.4f));
      float err = max_interior_error(s, render(s), ref::ReferenceOptions{});
      std::string what = std::string(one_normal ? "one normal" : "four normals") + (from_behind ? ", from behind" : "");
      RecordProperty("max_error " + what, std::to_string(err));
      EXPECT_LT(err, 2e-4f) << what;
    }
}

// One Gouraud triangle whose three vertex normals differ, so its vertex
// colours differ; the expected pixel is computed here from the equation at
// the vertices and the barycentric weights at the pixel centre.
struct GouraudCase {
  Scene scene;
  glm::dvec3 p[3];
  glm::dvec3 c[3]; // vertex colours
};

GouraudCase gouraud_triangle(bool perspective_correct) {
  GouraudCase g;
  g.scene = empty_scene(64, 48);
  Scene& s = g.scene;
  s.camera.eye = {0, 1.5, 3};
  s.camera.target = {0, 0, -1};
  s.render.perspective_correct = perspective_correct;
  Material m;
  m.kd = glm::vec3(0.8f, 0.6f, 0.4f);
  m.ka = glm::vec3(0.2f);
  m.ks = glm::vec3(0.3f);
  m.ns = 10;
  int mat = add_material(s, m);
  Mesh mesh;
  mesh.positions = {{-2.0f, 0.0f, 1.0f}, {2.0f, 0.0f, 1.0f}, {0.0f, 0.0f, -6.0f}}; // receding: w varies
  mesh.normals = {glm::normalize(glm::vec3(-0.6f, 1.0f, 0.2f)), glm::normalize(glm::vec3(0.7f, 1.0f, 0.0f)),
                  glm::normalize(glm::vec3(0.0f, 1.0f, -0.9f))};
  mesh.triangles = {{0, 1, 2}};
  add_object(s, mesh, mat, glm::dmat4(1.0), Shading::gouraud);
  s.lights.push_back(ambient_light(0.2f));
  s.lights.push_back(point_light({0.5, 2.0, 0.5}, 4.0f));
  ref::LightSet set = ref::expand_lights(s, 0);
  for (int i = 0; i < 3; ++i) {
    g.p[i] = glm::dvec3(mesh.positions[i]);
    glm::dvec3 n = glm::dvec3(mesh.normals[i]), v = glm::normalize(s.camera.eye - g.p[i]);
    ref::LightTerms t = ref::light_terms(set.emitters[0], g.p[i], n, v, m.ns, Reflection::phong, 1e-9);
    g.c[i] = glm::dvec3(m.ka) * set.ambient + glm::dvec3(m.kd) * t.diffuse + glm::dvec3(m.ks) * t.specular;
  }
  return g;
}

// Camera basis and projection of the test camera, in double.
struct Cam {
  glm::dvec3 eye, f, r, u;
  double t, aspect;
  explicit Cam(const Scene& s)
      : eye(s.camera.eye), f(glm::normalize(s.camera.target - s.camera.eye)),
        r(glm::normalize(glm::cross(f, s.camera.up))), u(glm::cross(r, f)),
        t(std::tan(glm::radians(s.camera.fov_y_deg) / 2)), aspect(double(s.image.width) / s.image.height) {}
  glm::dvec2 pixel(const Scene& s, glm::dvec3 p) const { // continuous pixel coordinates
    glm::dvec3 d = p - eye;
    double x = glm::dot(d, r) / glm::dot(d, f) / (t * aspect), y = glm::dot(d, u) / glm::dot(d, f) / t;
    return {(x + 1) / 2 * s.image.width, (1 - y) / 2 * s.image.height};
  }
  glm::dvec3 ray(const Scene& s, double px, double py) const {
    double x = px / s.image.width * 2 - 1, y = 1 - py / s.image.height * 2;
    return glm::normalize(f + r * (x * t * aspect) + u * (y * t));
  }
};

// 2D barycentrics of q in triangle (a, b, c).
glm::dvec3 bary2(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 q) {
  auto cross = [](glm::dvec2 u, glm::dvec2 v) { return u.x * v.y - u.y * v.x; };
  double area = cross(b - a, c - a);
  return {cross(b - q, c - q) / area, cross(c - q, a - q) / area, cross(a - q, b - q) / area};
}

void check_gouraud(bool perspective_correct) {
  GouraudCase g = gouraud_triangle(perspective_correct);
  const Scene& s = g.scene;
  Image img = render(s);
  Cam cam(s);
  glm::dvec2 q[3] = {cam.pixel(s, g.p[0]), cam.pixel(s, g.p[1]), cam.pixel(s, g.p[2])};
  int checked = 0;
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x) {
      glm::dvec2 centre(x + 0.5, y + 0.5);
      glm::dvec3 b2 = bary2(q[0], q[1], q[2], centre);
      if (b2.x < 0.01 || b2.y < 0.01 || b2.z < 0.01)
        continue; // outside or within snapping distance of an edge
      glm::dvec3 lambda = b2;
      if (perspective_correct) { // barycentrics of the point the pixel's ray hits
        glm::dvec3 d = cam.ray(s, centre.x, centre.y);
        glm::dvec3 n = glm::cross(g.p[1] - g.p[0], g.p[2] - g.p[0]);
        glm::dvec3 hit = cam.eye + d * (glm::dot(g.p[0] - cam.eye, n) / glm::dot(d, n));
        double area = glm::length(n);
        lambda = {glm::length(glm::cross(g.p[1] - hit, g.p[2] - hit)) / area,
                  glm::length(glm::cross(g.p[2] - hit, g.p[0] - hit)) / area,
                  glm::length(glm::cross(g.p[0] - hit, g.p[1] - hit)) / area};
      }
      glm::dvec3 want = lambda.x * g.c[0] + lambda.y * g.c[1] + lambda.z * g.c[2];
      glm::vec3 got = img.at(x, y);
      for (int k = 0; k < 3; ++k)
        ASSERT_NEAR(got[k], want[k], 1e-5 * std::max(1.0, want[k])) << "pixel " << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 300);
}

TEST(ShadingModels, GouraudIsPerspectiveCorrectBarycentricMixOfVertexColours) {
  check_gouraud(true);
}
TEST(ShadingModels, GouraudScreenLinearIsScreenSpaceBarycentricMix) {
  check_gouraud(false);
}

TEST(ShadingModels, PerspectiveCorrectAndScreenLinearDiffer) {
  // The lecture's artifact must be visible: the two modes differ on a receding triangle.
  Image a = render(gouraud_triangle(true).scene), b = render(gouraud_triangle(false).scene);
  float diff = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i)
    diff = std::max(diff, std::abs(a.rgb[i] - b.rgb[i]));
  EXPECT_GT(diff, 0.02f);
}

// An emissive half-plane whose edge runs down the middle of pixel column 8 of
// a 16x16 orthographic image (1 world unit = 1 pixel).
Scene half_covered_pixel_scene(int samples) {
  Scene s = empty_scene(16, 16);
  s.camera.projection = Projection::orthographic;
  s.camera.ortho_height = 16;
  s.render.samples = samples;
  Material m;
  m.kd = m.ka = glm::vec3(0.0f);
  m.ke = glm::vec3(1.0f, 0.5f, 0.25f);
  Mesh quad;
  quad.positions = {{-20, -20, 0}, {0.5f, -20, 0}, {0.5f, 20, 0}, {-20, 20, 0}};
  quad.normals.assign(4, glm::vec3(0, 0, 1));
  quad.triangles = {{0, 1, 2}, {0, 2, 3}};
  add_object(s, quad, add_material(s, m));
  return s;
}

TEST(ShadingModels, HalfCoveredPixelHasTheExactFraction) {
  for (int samples : {4, 16}) {
    Scene s = half_covered_pixel_scene(samples);
    Image img = render(s);
    glm::vec3 want = 0.5f * (glm::vec3(1.0f, 0.5f, 0.25f) + s.image.background);
    for (int y = 0; y < 16; ++y) {
      EXPECT_EQ(img.at(7, y), glm::vec3(1.0f, 0.5f, 0.25f)) << samples;
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(img.at(8, y)[k], want[k], 1e-6) << samples << " samples, row " << y;
      EXPECT_EQ(img.at(9, y), s.image.background) << samples;
    }
  }
}

Scene aov_scene() {
  Scene s = empty_scene(96, 72);
  s.camera.eye = {0.5, 2.5, 5};
  s.camera.target = {0, 0.4, 0};
  Material a, b;
  a.kd = glm::vec3(0.7f, 0.3f, 0.2f);
  a.ka = glm::vec3(0.3f);
  a.ks = glm::vec3(0.5f);
  a.ke = glm::vec3(0.05f, 0.0f, 0.1f);
  a.ns = 40;
  b.kd = glm::vec3(0.3f, 0.5f, 0.6f);
  b.ks = glm::vec3(0.2f);
  b.ns = 10;
  int ma = add_material(s, a), mb = add_material(s, b);
  add_object(s, make_sphere(0.7, 48, 24), ma, glm::translate(glm::dmat4(1.0), {-0.9, 0.7, 0}));
  add_object(s, make_sphere(0.7, 16, 8), ma, glm::translate(glm::dmat4(1.0), {0.9, 0.7, 0}), Shading::gouraud);
  add_object(s, make_cube({0.8, 0.8, 0.8}), mb, glm::translate(glm::dmat4(1.0), {0, 0.4, -1.5}), Shading::flat);
  add_object(s, make_plane(8, 8), mb);
  s.lights.push_back(ambient_light(0.15f));
  s.lights.push_back(point_light({2, 3, 2}, 12.0f));
  s.lights.push_back(directional_light({-1, -2, -1}, 0.4f));
  return s;
}

TEST(Aov, EveryAovAgreesWithTheReference) {
  Scene s = aov_scene();
  for (ref::Aov aov : {ref::Aov::normal, ref::Aov::albedo, ref::Aov::diffuse, ref::Aov::specular, ref::Aov::ambient,
                       ref::Aov::emission, ref::Aov::shadow}) {
    ref::ReferenceOptions ro;
    ro.aov = aov;
    float err = max_interior_error(s, render(s, std::string(ref::aov_name(aov))), ro);
    EXPECT_LT(err, 2e-4f) << ref::aov_name(aov);
  }
}

TEST(Aov, DepthIsViewDistanceAlongTheAxis) {
  Scene s = aov_scene();
  ref::ReferenceOptions ro;
  ro.aov = ref::Aov::depth;
  float err = max_interior_error(s, render(s, "depth"), ro);
  // Depths up to ~10 units. Float precision alone gives ~1e-6; the rest is
  // snapping: vertices move by up to 1/512 pixel, and on the floor near the
  // horizon depth changes by ~0.1 per pixel.
  EXPECT_LT(err, 5e-4f);
}

TEST(Aov, TriangleIdMatchesTheReferenceAwayFromEdges) {
  Scene s = aov_scene();
  Image got = render(s, "triangle-id");
  ref::ReferenceOptions ro;
  ro.aov = ref::Aov::triangle_id;
  ref::FloatImage want = ref::render_reference(s, ro);
  auto decode = [](const float* p) {
    return std::lround(p[0] * 255) + 256 * std::lround(p[1] * 255) + 65536 * std::lround(p[2] * 255) - 1;
  };
  std::size_t same = 0, pixels = got.rgb.size() / 3;
  for (std::size_t i = 0; i < pixels; ++i)
    same += decode(&got.rgb[3 * i]) == decode(&want.pixels[3 * i]);
  // Pixel centres within 1/256 pixel of an edge may fall either way (vertices
  // are snapped to the subpixel grid); everywhere else the ids are identical.
  EXPECT_GT(double(same) / double(pixels), 0.995);
}

TEST(Aov, UnknownAovIsAClearError) {
  Scene s = aov_scene();
  EXPECT_THROW(render(s, "normals"), std::runtime_error);
}

} // namespace
} // namespace clr::test
