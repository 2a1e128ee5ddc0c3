// Watertightness of closed meshes through the real vertex, setup (cull, clip,
// snap), bin and raster stages, in coverage-count mode (every covered sample
// counted, no depth test).
//
// Exact expectations used below:
//  - A closed mesh seen from outside (eye outside it, nothing clipped): every
//    ray enters and leaves it equally often, and with the top-left rule the
//    snapped, projected triangles tile the plane like the exact ones, so with
//    cull none every sample is covered exactly twice as often as with cull back
//    (front count F, total T: T == 2F at EVERY sample, silhouettes included).
//    For a convex mesh F is 0 or 1.
//  - Away from edges (ray more than 0.01 sample from every projected edge;
//    snapping moves a vertex by <= 1/512 sample) F and T equal the counts of a
//    double-precision ray cast of the same triangles.
//  - Camera inside a closed mesh: every ray leaves it exactly once more than it
//    enters, so with cull none every sample of the screen is covered an odd
//    number of times (exactly once for a convex mesh), with cull back never.
//  - Near plane cutting a closed mesh (cull none): what lies nearer than the
//    near plane is gone, so a ray through the cut disc sees only the back layer
//    (T == 1, F == 0), other rays through the silhouette see both (T == 2,
//    F == 1); the back layer stays watertight: T - F == 1 on the whole
//    silhouette interior.
#include "stability_support.hpp"
#include "support/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <random>
#include <tuple>

namespace clr::test {
namespace {

struct Counts {
  SceneCoverage front; // cull back
  SceneCoverage all;   // cull none
};

Counts both_cull_modes(Scene s) {
  Counts c;
  for (Object& o : s.objects)
    o.cull = Cull::back;
  c.front = scene_coverage(s);
  for (Object& o : s.objects)
    o.cull = Cull::none;
  c.all = scene_coverage(s);
  return c;
}

Scene with_cull(Scene s, Cull cull) {
  for (Object& o : s.objects)
    o.cull = cull;
  return s;
}

// Checks T == 2F everywhere, F <= max_front, and both against the ray cast
// away from edges. Returns the number of samples covered by front faces.
std::uint64_t expect_closed_mesh_counts(const Scene& s, int max_front, const std::string& what) {
  Counts c = both_cull_modes(s);
  RayReference ref_f = ray_reference(with_cull(s, Cull::back));
  RayReference ref_t = ray_reference(with_cull(s, Cull::none));
  EXPECT_LT(ref_f.ambiguous_share(), 0.1) << what;
  int bad = 0;
  for (int y = 0; y < c.front.height && bad < 10; ++y)
    for (int x = 0; x < c.front.width && bad < 10; ++x) {
      std::uint32_t f = c.front.at(x, y), t = c.all.at(x, y);
      if (t != 2 * f || f > std::uint32_t(max_front)) {
        ADD_FAILURE() << what << ": sample " << x << "," << y << " front " << f << " total " << t;
        ++bad;
      }
      const RayCount& rf = ref_f.at(x, y);
      const RayCount& rt = ref_t.at(x, y);
      if (!rf.ambiguous && f != std::uint32_t(rf.front)) {
        ADD_FAILURE() << what << ": sample " << x << "," << y << " front " << f << ", exact " << rf.front;
        ++bad;
      }
      if (!rt.ambiguous && t != std::uint32_t(rt.front + rt.back)) {
        ADD_FAILURE() << what << ": sample " << x << "," << y << " total " << t << ", exact " << rt.front + rt.back;
        ++bad;
      }
    }
  EXPECT_EQ(c.front.counters.fragments, c.front.total()) << what;
  EXPECT_EQ(c.all.counters.fragments, c.all.total()) << what;
  return c.front.total();
}

struct MeshCase {
  const char* name;
  Mesh (*make)();
  int max_front; // 1 for convex meshes
};

Mesh sphere() {
  return make_sphere(1.0, 24, 12);
}
Mesh fine_sphere() {
  return make_sphere(1.0, 96, 48);
}
Mesh torus() {
  return make_torus(0.75, 0.25, 32, 12);
}
Mesh cube() {
  return make_cube({1.6, 1.2, 1.9});
}
Mesh cylinder() {
  return make_cylinder(0.8, 1.7, 20);
}

const MeshCase kMeshes[] = {{"sphere", sphere, 1},
                            {"fine_sphere", fine_sphere, 1},
                            {"torus", torus, 2},
                            {"cube", cube, 1},
                            {"cylinder", cylinder, 1}};

// Closed meshes from random directions and distances, through a perspective
// camera (some poses put the mesh partly outside the screen: guard band).
TEST(Watertight, ClosedMeshesFromRandomViews) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const MeshCase& m : kMeshes)
    for (int pose = 0; pose < 4; ++pose) {
      Scene s = empty_scene(72, 56);
      glm::dvec3 dir = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
      double dist = 2.2 + 2.0 * (u(rng) + 1.0);
      s.camera.eye = dir * dist;
      s.camera.target = {0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng)};
      s.camera.up = glm::normalize(glm::dvec3(u(rng), 1.0, u(rng)));
      s.camera.near = 0.05;
      s.camera.far = 100;
      glm::dmat4 model = glm::rotate(glm::dmat4(1.0), 3.0 * u(rng), glm::normalize(glm::dvec3(u(rng), u(rng), 1)));
      add_object(s, m.make(), 0, model);
      std::string what = std::string(m.name) + " pose " + std::to_string(pose);
      std::uint64_t covered = expect_closed_mesh_counts(s, m.max_front, what);
      EXPECT_GT(covered, 50u) << what;
    }
}

// With 4x supersampling the sample grid is 2x finer; the same rules hold.
TEST(Watertight, SupersampledSphereAndTorus) {
  for (const MeshCase& m : {kMeshes[1], kMeshes[2]}) {
    Scene s = empty_scene(40, 30);
    s.render.samples = 4;
    s.camera.eye = {0.4, 1.5, 3.2};
    add_object(s, m.make(), 0);
    expect_closed_mesh_counts(s, m.max_front, m.name);
  }
}

// Orthographic camera with 1 world unit = 1 sample, so a box's corners land
// exactly on sample centres (x.5) and its vertical and horizontal edges, and
// the diagonals of its grid faces, run exactly through sample centres. The
// top-left rule decides: left and top edges are in, right and bottom are out,
// so the front face covers exactly columns [x0, x1) and rows [y0, y1); the
// side faces are edge-on (zero area) and add nothing.
Mesh grid_box(int nx, int ny, int nz, double sx, double sy, double sz) {
  // A closed box [0,sx]x[0,sy]x[0,sz] with every face an n x m grid of quads,
  // split alternately along both diagonals; corners shared by index.
  Mesh m;
  std::map<std::tuple<float, float, float>, std::uint32_t> index;
  auto vertex = [&](glm::dvec3 dp) {
    glm::vec3 p(dp);
    auto [it, added] = index.try_emplace({p.x, p.y, p.z}, std::uint32_t(m.positions.size()));
    if (added) {
      m.positions.push_back(p);
      m.normals.push_back(glm::vec3(0.0f));
    }
    return it->second;
  };
  struct Face {
    glm::dvec3 origin, u, v; // u x v points outwards
    int nu, nv;
  };
  const Face faces[6] = {{{0, 0, sz}, {sx, 0, 0}, {0, sy, 0}, nx, ny},   {{sx, 0, 0}, {-sx, 0, 0}, {0, sy, 0}, nx, ny},
                         {{sx, 0, sz}, {0, 0, -sz}, {0, sy, 0}, nz, ny}, {{0, 0, 0}, {0, 0, sz}, {0, sy, 0}, nz, ny},
                         {{0, sy, sz}, {sx, 0, 0}, {0, 0, -sz}, nx, nz}, {{0, 0, 0}, {sx, 0, 0}, {0, 0, sz}, nx, nz}};
  for (const Face& f : faces)
    for (int j = 0; j < f.nv; ++j)
      for (int i = 0; i < f.nu; ++i) {
        auto p = [&](int a, int b) { return vertex(f.origin + f.u * (double(a) / f.nu) + f.v * (double(b) / f.nv)); };
        std::uint32_t a = p(i, j), b = p(i + 1, j), c = p(i + 1, j + 1), d = p(i, j + 1);
        if ((i + j) % 2) {
          m.triangles.push_back({a, b, c});
          m.triangles.push_back({a, c, d});
        } else {
          m.triangles.push_back({a, b, d});
          m.triangles.push_back({b, c, d});
        }
      }
  m.source = "test:grid_box";
  return m;
}

Scene pixel_aligned_scene(int w, int h) {
  Scene s = empty_scene(w, h);
  s.camera.projection = Projection::orthographic;
  s.camera.ortho_height = h; // 1 world unit = 1 sample; view centre at sample (w/2, h/2)
  s.camera.eye = {0, 0, 100};
  s.camera.target = {0, 0, 0};
  s.camera.near = 1;
  s.camera.far = 1000;
  return s;
}

TEST(Watertight, PixelAlignedBoxEdgesAndVerticesOnSampleCentres) {
  const int w = 64, h = 64;
  for (auto [nx, ny] : {std::pair{1, 1}, std::pair{4, 2}, std::pair{8, 8}, std::pair{32, 16}}) {
    Scene s = pixel_aligned_scene(w, h);
    // Sample x = world x + 32, sample y = 32 - world y: the box's front face
    // spans samples x in [8.5, 40.5], y in [7.5, 55.5].
    glm::dmat4 model = glm::translate(glm::dmat4(1.0), {8.5 - 32, 32 - 55.5, -10});
    add_object(s, grid_box(nx, ny, 4, 32, 48, 20), 0, model);
    Counts c = both_cull_modes(s);
    std::string what = "grid " + std::to_string(nx) + "x" + std::to_string(ny);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        std::uint32_t want = (x >= 8 && x < 40 && y >= 7 && y < 55) ? 1 : 0;
        ASSERT_EQ(c.front.at(x, y), want) << what << " front at " << x << "," << y;
        ASSERT_EQ(c.all.at(x, y), 2 * want) << what << " both at " << x << "," << y;
      }
    EXPECT_EQ(c.front.counters.fragments, 32u * 48u);
  }
}

// The pole of a UV sphere, where `segments` triangles meet, exactly on a sample
// centre (odd image size: the view axis hits sample (32, 32)'s centre), both in
// an orthographic and a perspective view down the pole axis.
TEST(Watertight, SpherePoleVertexOnSampleCentre) {
  for (bool ortho : {true, false})
    for (int segments : {3, 8, 32, 97}) {
      Scene s = empty_scene(65, 65);
      s.camera.eye = {0, 5, 0};
      s.camera.target = {0, 0, 0};
      s.camera.up = {0, 0, -1};
      if (ortho) {
        s.camera.projection = Projection::orthographic;
        s.camera.ortho_height = 2.6;
      }
      add_object(s, make_sphere(1.0, segments, 7), 0);
      std::string what = std::string(ortho ? "ortho" : "perspective") + " segments " + std::to_string(segments);
      Counts c = both_cull_modes(s);
      EXPECT_EQ(c.front.at(32, 32), 1u) << what;
      EXPECT_EQ(c.all.at(32, 32), 2u) << what;
      expect_closed_mesh_counts(s, 1, what);
    }
}

// Camera inside a closed mesh: triangles all around the eye, many crossing the
// near plane (vertices behind the eye) and the guard band. Every sample of the
// screen is covered exactly once (convex mesh), never with cull back.
TEST(Watertight, CameraInsideClosedConvexMeshCoversEverySampleOnce) {
  struct Inside {
    const char* name;
    Mesh mesh;
    glm::dvec3 eye, target;
  };
  Inside cases[] = {
      {"sphere", make_sphere(10.0, 48, 24), {0.3, -0.2, 0.1}, {1, 0.2, -3}},
      {"cube", make_cube({2.0, 2.0, 2.0}), {0.3, 0.2, 0.1}, {1, 0.7, -3}},
      {"cube corner view", make_cube({2.0, 2.0, 2.0}), {-0.9, -0.9, 0.9}, {1, 1, -1}},
      {"cylinder", make_cylinder(1.0, 3.0, 40), {0.1, 1.2, 0.0}, {0.4, -1, -0.3}},
  };
  for (Inside& in : cases) {
    Scene s = empty_scene(80, 60);
    s.camera.eye = in.eye;
    s.camera.target = in.target;
    s.camera.fov_y_deg = 100;
    s.camera.near = 0.01;
    s.camera.far = 1000;
    add_object(s, in.mesh, 0);
    Counts c = both_cull_modes(s);
    EXPECT_GT(c.all.counters.outside + c.all.counters.clipped, 0u) << in.name; // behind the eye
    // The big faces of the box and the cylinder run past the eye: clipped
    // at the near plane (vertices behind the eye) and the guard band.
    if (in.mesh.triangles.size() < 200) {
      EXPECT_GT(c.all.counters.clipped, 0u) << in.name;
    }
    for (int y = 0; y < c.all.height; ++y)
      for (int x = 0; x < c.all.width; ++x) {
        ASSERT_EQ(c.all.at(x, y), 1u) << in.name << " sample " << x << "," << y;
        ASSERT_EQ(c.front.at(x, y), 0u) << in.name << " sample " << x << "," << y;
      }
  }
}

// Inside the tube of a torus: rays leave the tube once, and may cross the tube
// again on the far side (enter + leave): odd counts, matching the ray cast.
TEST(Watertight, CameraInsideTorusTube) {
  Scene s = empty_scene(80, 60);
  s.camera.eye = {0.75, 0.05, 0.02};
  s.camera.target = {-1, 0.1, 0.3};
  s.camera.fov_y_deg = 90;
  s.camera.near = 0.002;
  s.camera.far = 100;
  add_object(s, make_torus(0.75, 0.25, 64, 24), 0);
  Counts c = both_cull_modes(s);
  RayReference ref = ray_reference(with_cull(s, Cull::none));
  EXPECT_GT(c.all.counters.outside, 0u);
  int odd = 0, matched = 0;
  for (int y = 0; y < c.all.height; ++y)
    for (int x = 0; x < c.all.width; ++x) {
      std::uint32_t t = c.all.at(x, y), f = c.front.at(x, y);
      ASSERT_EQ(t % 2, 1u) << "sample " << x << "," << y;
      ASSERT_EQ(t, 2 * f + 1) << "sample " << x << "," << y; // one more exit than entries
      odd += t > 1;
      if (!ref.at(x, y).ambiguous) {
        ASSERT_EQ(t, std::uint32_t(ref.at(x, y).front + ref.at(x, y).back)) << "sample " << x << "," << y;
        ++matched;
      }
    }
  EXPECT_GT(odd, 0); // some rays see the far side of the ring
  EXPECT_GT(matched, 80 * 60 / 2);
}

// The near plane cuts a sphere seen from outside: the cap nearer than the near
// plane is removed. Exact expectation in the header comment; checked against
// the ray cast away from edges (which clips at the near plane in double), and
// T - F <= 1, F <= 1 everywhere.
TEST(Watertight, NearPlaneCutsClosedMesh) {
  struct Cut {
    const char* name;
    Mesh mesh;
    double eye_z, near;
  };
  Cut cuts[] = {{"sphere", make_sphere(1.0, 64, 32), 3.0, 2.3},
                {"cube", make_cube({1.5, 1.5, 1.5}), 3.0, 2.5},
                {"torus", make_torus(0.75, 0.25, 48, 16), 2.0, 1.9}};
  for (Cut& cut : cuts) {
    Scene s = empty_scene(96, 72);
    s.camera.eye = {0.05, 0.1, cut.eye_z};
    s.camera.target = {0, 0, 0};
    s.camera.near = cut.near;
    s.camera.far = 100;
    glm::dmat4 model = glm::rotate(glm::dmat4(1.0), 0.4, glm::dvec3(1, 0.3, 0));
    add_object(s, cut.mesh, 0, model);
    Counts c = both_cull_modes(s);
    RayReference ref = ray_reference(with_cull(s, Cull::none));
    EXPECT_GT(c.all.counters.clipped, 0u) << cut.name;
    EXPECT_LT(ref.ambiguous_share(), 0.1) << cut.name;
    int disc = 0, both = 0;
    for (int y = 0; y < c.all.height; ++y)
      for (int x = 0; x < c.all.width; ++x) {
        std::uint32_t t = c.all.at(x, y), f = c.front.at(x, y);
        ASSERT_GE(t, f);
        const RayCount& r = ref.at(x, y);
        if (r.ambiguous)
          continue;
        ASSERT_EQ(f, std::uint32_t(r.front)) << cut.name << " front at " << x << "," << y;
        ASSERT_EQ(t - f, std::uint32_t(r.back)) << cut.name << " back at " << x << "," << y;
        if (std::string(cut.name) != "torus") {
          ASSERT_LE(t - f, 1u);
          ASSERT_LE(f, 1u);
          disc += t == 1 && f == 0;
          both += t == 2 && f == 1;
        }
      }
    if (std::string(cut.name) != "torus") {
      EXPECT_GT(disc, 200) << cut.name << ": the near plane should cut a disc";
      EXPECT_GT(both, 50) << cut.name << ": and leave a ring of both layers";
    }
  }
}

// Transparent surfaces: a crack or a double-covered sample would blend one
// layer too few or too many, so the transparency path must see exactly the
// raster stage's coverage. Every object becomes emissive white with alpha
// 1/2 over black (cull none, exact linked lists): a sample under n layers is
// exactly 1 - 2^-n in float, so the image gives n back at every sample, which
// must equal the coverage count of the same scene (itself checked watertight
// above), silhouettes, shared edges, vertices on sample centres and
// near-plane cuts included.
Scene transparent_white(Scene s) {
  Material m;
  m.name = "half-transparent white";
  m.ka = m.kd = m.ks = glm::vec3(0.0f);
  m.ke = glm::vec3(1.0f);
  m.alpha = 0.5f;
  int mat = add_material(s, m);
  for (Object& o : s.objects) {
    o.material_override = mat;
    o.transparent = true;
    o.cull = Cull::none;
  }
  s.lights.clear();
  s.image.background = glm::vec3(0.0f);
  s.render.transparency = Transparency::linked_list;
  s.render.max_layers = 16;
  return s;
}

void expect_layers_equal_coverage(const Scene& opaque, const std::string& what) {
  Scene s = transparent_white(opaque);
  SceneCoverage cov = scene_coverage(with_cull(opaque, Cull::none));
  RenderResult img = render_float(s);
  ASSERT_EQ(img.width, cov.width) << what;
  ASSERT_EQ(img.height, cov.height) << what;
  int bad = 0;
  std::uint64_t layers = 0;
  for (int y = 0; y < img.height && bad < 10; ++y)
    for (int x = 0; x < img.width && bad < 10; ++x) {
      float v = img.rgb[(std::size_t(y) * img.width + x) * 3];
      int n = int(std::lround(-std::log2(std::max(1.0 - double(v), 1e-12))));
      bool whole = std::fabs(double(v) - (1.0 - std::ldexp(1.0, -n))) <= 1e-6;
      if (!whole || std::uint32_t(n) != cov.at(x, y)) {
        ADD_FAILURE() << what << ": sample " << x << "," << y << " value " << v << " (" << n
                      << " layers), coverage count " << cov.at(x, y);
        ++bad;
      }
      layers += std::uint32_t(n);
    }
  EXPECT_GT(layers, 100u) << what;
}

TEST(Watertight, TransparentLayersEqualTheCoverageCount) {
  {
    Scene s = empty_scene(72, 56);
    s.camera.eye = {1.3, 1.9, 2.4};
    add_object(s, make_sphere(1.0, 48, 24), 0);
    expect_layers_equal_coverage(s, "sphere");
  }
  {
    Scene s = empty_scene(72, 56);
    s.camera.eye = {0.4, 1.5, 3.2};
    add_object(s, make_torus(0.75, 0.25, 32, 12), 0);
    expect_layers_equal_coverage(s, "torus");
  }
  {
    // 97 slivers meeting at a pole vertex on a sample centre.
    Scene s = empty_scene(65, 65);
    s.camera.eye = {0, 5, 0};
    s.camera.up = {0, 0, -1};
    s.camera.projection = Projection::orthographic;
    s.camera.ortho_height = 2.6;
    add_object(s, make_sphere(1.0, 97, 7), 0);
    expect_layers_equal_coverage(s, "pole on a sample centre");
  }
  {
    // Edges along sample rows and columns, vertices on sample centres.
    Scene s = pixel_aligned_scene(64, 64);
    add_object(s, grid_box(8, 8, 4, 32, 48, 20), 0, glm::translate(glm::dmat4(1.0), {8.5 - 32, 32 - 55.5, -10}));
    expect_layers_equal_coverage(s, "pixel-aligned grid box");
  }
  {
    // The near plane cuts the sphere: clipped triangles.
    Scene s = empty_scene(96, 72);
    s.camera.eye = {0.05, 0.1, 3.0};
    s.camera.near = 2.3;
    add_object(s, make_sphere(1.0, 64, 32), 0, glm::rotate(glm::dmat4(1.0), 0.4, glm::dvec3(1, 0.3, 0)));
    expect_layers_equal_coverage(s, "near plane through the sphere");
  }
}

} // namespace
} // namespace clr::test
