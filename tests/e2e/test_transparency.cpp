// Transparency end to end: linked lists against the exact reference (every
// hit along the ray sorted and blended in double), order independence under
// shuffled triangles, deterministic ties, max_layers, pool growth and the
// memory cap; sorted and weighted as the cheaper approximations.
#include "clr_shared.h"
#include "support/reference_compare.hpp"
#include "support/scene_builder.hpp"
#include "support/test_paths.hpp"

#include <algorithm>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>
#include <regex>

namespace clr::test {
namespace {

Material glass(glm::vec3 kd, float alpha) {
  Material m;
  m.kd = kd;
  m.ka = kd * 0.3f;
  m.ks = glm::vec3(0.6f);
  m.ns = 80;
  m.alpha = alpha;
  return m;
}

// Overlapping glass spheres in front of an opaque floor and box.
Scene glass_scene(Transparency method, int max_layers = 16) {
  Scene s = empty_scene(128, 96);
  s.camera.eye = {0.3, 2.0, 4.5};
  s.camera.target = {0, 0.6, 0};
  s.render.transparency = method;
  s.render.max_layers = max_layers;
  Material floor;
  floor.kd = glm::vec3(0.5f, 0.55f, 0.6f);
  add_object(s, make_plane(6, 6), add_material(s, floor));
  add_object(s, make_cube({0.6, 0.6, 0.6}), add_material(s, floor), glm::translate(glm::dmat4(1.0), {0.3, 0.3, -0.8}));
  glm::vec3 colours[3] = {{0.9f, 0.2f, 0.1f}, {0.1f, 0.8f, 0.2f}, {0.2f, 0.3f, 0.9f}};
  glm::dvec3 centres[3] = {{-0.5, 0.6, 0.2}, {0.1, 0.7, 0.5}, {0.6, 0.6, 0.1}};
  for (int i = 0; i < 3; ++i) {
    Object& o = add_object(s, make_sphere(0.55, 48, 24), add_material(s, glass(colours[i], 0.3f + 0.15f * i)),
                           glm::translate(glm::dmat4(1.0), centres[i]));
    o.cull = Cull::none;
    o.casts_shadows = false;
  }
  s.lights.push_back(ambient_light(0.15f));
  s.lights.push_back(point_light({2, 3, 2}, 12.0f));
  return s;
}

// The same scene with each object's triangles in a random order.
Scene shuffled(Scene s, std::uint32_t seed) {
  std::mt19937 rng(seed);
  for (Object& o : s.objects) {
    Mesh m = *o.mesh;
    std::shuffle(m.triangles.begin(), m.triangles.end(), rng);
    o.mesh = std::make_shared<Mesh>(std::move(m));
  }
  return s;
}

TEST(Transparency, LinkedListMatchesExactReference) {
  Scene s = glass_scene(Transparency::linked_list);
  // Float shading of up to 6 blended layers vs double: 1e-4 in linear colour
  // (measured 3.4e-5).
  float err = max_interior_error(s, render(s), ref::ReferenceOptions{});
  RecordProperty("linked_list_error", std::to_string(err));
  EXPECT_LT(err, 1e-4f);
}

TEST(Transparency, LinkedListAndWeightedAreOrderIndependent) {
  for (Transparency method : {Transparency::linked_list, Transparency::weighted}) {
    Scene s = glass_scene(method);
    Image base = render(s);
    for (std::uint32_t seed : {1u, 2u, 3u}) {
      Image other = render(shuffled(s, seed));
      ASSERT_EQ(base.rgb, other.rgb) << "method " << int(method) << " seed " << seed;
    }
  }
}

TEST(Transparency, SortedAndWeightedApproximateTheReference) {
  // The cheaper methods are wrong by design; the errors are measured in
  // docs/accuracy.md. Here: they render, stay finite and near the reference.
  for (auto [method, bound] : {std::pair{Transparency::sorted, 0.1f}, std::pair{Transparency::weighted, 0.35f}}) {
    Scene s = glass_scene(method);
    Image img = render(s);
    for (float v : img.rgb)
      ASSERT_TRUE(std::isfinite(v));
    float err = max_interior_error(s, img, ref::ReferenceOptions{});
    RecordProperty(method == Transparency::sorted ? "sorted_error" : "weighted_error", std::to_string(err));
    EXPECT_LT(err, bound) << int(method);
  }
}

// Coplanar transparent quads, one per colour, all facing the camera at z = 0.
Scene coplanar_quads(const std::vector<glm::vec3>& colours, float alpha, int max_layers = 16, double spacing = 0.0) {
  Scene s = empty_scene(32, 32);
  s.camera.projection = Projection::orthographic;
  s.camera.ortho_height = 4;
  s.render.transparency = Transparency::linked_list;
  s.render.max_layers = max_layers;
  s.image.background = glm::vec3(0.0f);
  for (std::size_t i = 0; i < colours.size(); ++i) {
    Material m;
    m.kd = m.ka = glm::vec3(0.0f);
    m.ke = colours[i];
    m.alpha = alpha;
    Object& o = add_object(s, make_plane(10, 10), add_material(s, m),
                           glm::rotate(glm::translate(glm::dmat4(1.0), {0, 0, -spacing * double(i)}),
                                       glm::radians(90.0), glm::dvec3(1, 0, 0)));
    o.cull = Cull::none;
  }
  return s;
}

// Blends layers given nearest first over `below`.
glm::vec3 blend_front_to_back_order(const std::vector<glm::vec3>& nearest_first, float alpha, glm::vec3 below) {
  glm::vec3 c = below;
  for (std::size_t i = nearest_first.size(); i-- > 0;)
    c = alpha * nearest_first[i] + (1 - alpha) * c;
  return c;
}

TEST(Transparency, EqualDepthsResolveByTriangleId) {
  // At exactly equal depth the lower triangle id is in front, every run, in
  // the linked lists (resolve.cl) and in the sorted method (oit_sorted.cl),
  // as in the opaque visibility buffer.
  std::vector<glm::vec3> colours = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (Transparency method : {Transparency::linked_list, Transparency::sorted}) {
    SCOPED_TRACE(method == Transparency::sorted ? "sorted" : "linked-list");
    Scene s = coplanar_quads(colours, 0.5f);
    s.render.transparency = method;
    Image first = render(s);
    glm::vec3 want = blend_front_to_back_order(colours, 0.5f, glm::vec3(0.0f));
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(first.at(16, 16)[k], want[k], 1e-6f);
    for (int run = 0; run < 4; ++run)
      ASSERT_EQ(render(s).rgb, first.rgb);
  }
}

TEST(Transparency, MaxLayersKeepsTheNearestAndFoldsTheRest) {
  // 6 parallel quads 0.1 apart, K = 2: the two nearest blend exactly, the
  // other four fold into one layer behind them: opacity 1 - prod(1 - a),
  // colour the alpha-weighted mean.
  std::vector<glm::vec3> colours = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
  float a = 0.4f;
  Scene s = coplanar_quads(colours, a, 2, 0.1);
  Image img = render(s);
  glm::vec3 tail(0.0f);
  for (std::size_t i = 2; i < colours.size(); ++i)
    tail += colours[i] / 4.0f;
  float a_tail = 1.0f - std::pow(1.0f - a, 4.0f);
  glm::vec3 below = a_tail * tail;
  glm::vec3 want = blend_front_to_back_order({colours[0], colours[1]}, a, below);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(img.at(16, 16)[k], want[k], 1e-5f) << k;
  // With enough layers it is the exact blend of all six.
  Image all = render(coplanar_quads(colours, a, 8, 0.1));
  glm::vec3 exact = blend_front_to_back_order(colours, a, glm::vec3(0.0f));
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(all.at(16, 16)[k], exact[k], 1e-5f) << k;
}

TEST(Transparency, ThousandCoplanarLayersOnOnePixelAreDeterministicAndCounted) {
  // 1,000 coplanar full-screen quads: 1,000 fragments on every sample at one
  // depth. The 16 lowest triangle ids (ties go to the lower id) blend
  // exactly, the other 984 fold into one layer; every fragment is stored
  // (the pool grows), none dropped, and the image is the same every run.
  const glm::vec3 palette[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<glm::vec3> colours;
  for (int i = 0; i < 1000; ++i)
    colours.push_back(palette[i % 3]);
  const float a = 0.01f;
  Scene s = coplanar_quads(colours, a, 16, 0.0);
  Renderer r;
  RenderResult first = r.render(s);
  EXPECT_EQ(r.stats().counters.oit_dropped, 0u);
  EXPECT_EQ(r.stats().counters.oit_stored, 1000u * 32u * 32u);
  EXPECT_EQ(r.stats().counters.oit_max_list, 1000u);
  EXPECT_EQ(r.stats().counters.image_samples, 32u * 32u);
  glm::vec3 tail(0.0f);
  for (std::size_t i = 16; i < colours.size(); ++i)
    tail += colours[i] / 984.0f;
  float a_tail = 1.0f - std::pow(1.0f - a, 984.0f);
  glm::vec3 want = blend_front_to_back_order({colours.begin(), colours.begin() + 16}, a, a_tail * tail);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(first.rgb[3 * (16 * 32 + 16) + k], want[k], 1e-4f) << k;
  for (float v : first.rgb)
    ASSERT_TRUE(std::isfinite(v));
  for (int run = 0; run < 2; ++run)
    ASSERT_EQ(Renderer().render(s).rgb, first.rgb) << "run " << run + 2;
}

TEST(Transparency, PoolGrowsAndRendersAgainOnOverflow) {
  // 40 full-screen layers: 40 fragments per sample, far more than the first
  // estimate of 2 per sample.
  std::vector<glm::vec3> colours(40, glm::vec3(0.2f, 0.4f, 0.6f));
  Scene s = coplanar_quads(colours, 0.05f, 64, 0.01);
  Renderer r;
  RenderResult out = r.render(s);
  EXPECT_GE(r.stats().retries, 1);
  EXPECT_EQ(r.stats().counters.oit_dropped, 0u);
  EXPECT_EQ(r.stats().counters.oit_stored, 40u * 32u * 32u);
  EXPECT_EQ(r.stats().counters.oit_max_list, 40u) << "the longest list, counted by the resolve after the re-render";
  glm::vec3 exact = blend_front_to_back_order(colours, 0.05f, glm::vec3(0.0f));
  EXPECT_NEAR(out.rgb[3 * (16 * 32 + 16)], exact.r, 1e-5f);
}

TEST(Transparency, SmallMemoryCapDropsCountedFragments) {
  std::vector<glm::vec3> colours(40, glm::vec3(0.2f, 0.4f, 0.6f));
  Scene s = coplanar_quads(colours, 0.05f, 64, 0.01);
  RenderOptions o;
  o.oit_memory_cap = 10000 * sizeof(clr_OitNode);
  Renderer r(o);
  RenderResult out = r.render(s);
  EXPECT_EQ(r.stats().counters.oit_stored, 10000u);
  EXPECT_EQ(r.stats().counters.oit_dropped, 40u * 32u * 32u - 10000u);
  for (float v : out.rgb)
    ASSERT_TRUE(std::isfinite(v));
}

// The CLI's --oit-memory sets the pool cap: the gallery's glass spheres at
// 64 x 48 with a 10 KiB cap store 320 fragments and count the rest as dropped.
std::string render_stats(const std::string& extra) {
  std::string cmd = "\"" + clraster_binary().string() + "\" render \"" +
                    (source_dir() / "scenes" / "lecture" / "26-glass-spheres.json").string() +
                    "\" --width 64 --height 48 --stats " + extra + " 2>&1";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[4096];
    while (std::fgets(buf, sizeof buf, p))
      out += buf;
    pclose(p);
  }
  return out;
}

TEST(Transparency, CliMemoryCapDropsAndCountsFragments) {
  std::smatch m;
  std::string capped = render_stats("--oit-memory 0.009765625 -o " +
                                    (std::filesystem::temp_directory_path() / "clraster-oit-cap.png").string());
  const std::regex line(R"(transparency: (\d+) fragments stored .*, (\d+) dropped \(memory cap\))");
  ASSERT_TRUE(std::regex_search(capped, m, line)) << capped;
  EXPECT_EQ(std::stoul(m[1]), 10240u / sizeof(clr_OitNode));
  EXPECT_GT(std::stoul(m[2]), 0u);
  std::string full = render_stats("-o " + (std::filesystem::temp_directory_path() / "clraster-oit-full.png").string());
  ASSERT_TRUE(std::regex_search(full, m, line)) << full;
  EXPECT_EQ(std::stoul(m[2]), 0u);
}

TEST(Transparency, OpaqueSceneAllocatesNoTransparencyBuffers) {
  Scene s = glass_scene(Transparency::linked_list);
  for (std::size_t i = 2; i < s.objects.size(); ++i) {
    s.objects[i].transparent = false;
    s.materials[std::size_t(s.objects[i].material_override)].alpha = 1.0f;
  }
  Renderer r;
  r.render(s);
  EXPECT_EQ(r.stats().counters.oit_pool_bytes, 0u);
  for (const StageTime& t : r.stats().stages)
    EXPECT_EQ(t.stage.find("transparency"), std::string::npos) << t.stage;
}

} // namespace
} // namespace clr::test
