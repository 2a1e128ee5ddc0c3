// The numeric property of issue 17: every value the loader accepts is
// representable where the kernels use it. For every numeric key of the format
// (enumerated from the loader's key tables, scene_keys.hpp, so keys added
// later are tested without changes here), values are drawn as sign times a
// log-uniform magnitude across the whole double range, plus 0, the bounds of
// the key's range and the doubles just outside them, float's limits and
// overflow points; one key at a time, then a few at a time. Every scene is
// loaded; an accepted one is rendered at 32 x 32 and every sample must be
// finite, a rejected one must fail with a one-line message naming the file.
//
// The seed is fixed. CI runs every special value of every key, then random
// cases for 25 s; CLRASTER_FUZZ_SECONDS=N runs the random cases for N seconds
// (and compiles every kernel variant the values need, see program budget).
// Warm, the three tests take about 60 s; on a cold PoCL kernel cache the base
// scene's kernels compile first (about 75 s on the 2-core CI host).
#include "clraster/clraster.hpp"
#include "render/feature_plan.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_keys.hpp"
#include "scene/scene_load.hpp"
#include "support/test_paths.hpp"

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <sstream>

namespace clr {
namespace {

namespace fs = std::filesystem;
namespace jr = json_reader;
using nlohmann::json;

// Every section of the format appears in this scene (material m is a cut-out,
// alpha_mode mask, so its alpha and alpha_cutoff are varied through the
// rasterizer's and the shadow maps' alpha test); the contexts below say
// where (a light type or primitive more than once where keys behave
// differently, e.g. a shadow map and a planar shadow).
const char* base_scene = R"({
  "format": "clraster-scene/1",
  "image": { "width": 32, "height": 32, "background": [0.1, 0.1, 0.1] },
  "camera": { "eye": [0, 2, 6], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45, "height": 4,
              "near": 0.1, "far": 100 },
  "render": { "samples": 1, "transparency": { "method": "linked-list", "max_layers": 8 } },
  "animation": { "fps": 10, "frames": [0, 10] },
  "materials": {
    "m": { "ka": 0.2, "kd": [0.8, 0.5, 0.3], "ks": 0.5, "ke": 0, "ns": 20, "alpha": 1, "alpha_mode": "mask" },
    "glass": { "kd": 0.9, "ks": 0.3, "alpha": 0.5 }
  },
  "lights": [
    { "type": "ambient", "color": 1, "intensity": 0.1 },
    { "type": "point", "color": 1, "intensity": 1, "position": [2, 4, 2], "attenuation": [1, 0, 0.01],
      "shadow": { "method": "map", "resolution": 64, "bias": 0.01, "pcf": 2 },
      "area": { "size": [0.5, 0.5], "samples": 4 } },
    { "type": "spot", "color": [1, 0.9, 0.8], "intensity": 1, "position": [-2, 4, 2], "direction": [0.5, -1, -0.5],
      "cutoff": 40, "exponent": 2, "attenuation": [0, 0, 1], "shadow": { "method": "volume" } },
    { "type": "directional", "color": 1, "intensity": 0.5, "direction": [0, -1, -0.3],
      "shadow": { "method": "planar", "plane": [0, 1, 0, 1] } },
    { "type": "spot", "intensity": 2, "position": [0, 5, 3], "direction": [0, -1, -0.5], "cutoff": 30,
      "shadow": { "method": "map", "resolution": 64 } }
  ],
  "objects": [
    { "primitive": "sphere", "material": "m", "radius": 0.5, "segments": 12, "rings": 6,
      "transform": { "translate": [-1, 0, 0] } },
    { "primitive": "torus", "material": "glass", "radius": 0.5, "tube": 0.2, "segments": 12, "rings": 6,
      "transform": { "translate": [1, 0, 0], "rotate": [1, 0, 0, 30], "scale": 1 } },
    { "primitive": "cylinder", "radius": 0.3, "height": 1, "segments": 12, "shading": "gouraud",
      "transform": { "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -1, 1] } },
    { "primitive": "cube", "size": 0.5, "shading": "flat", "transform": { "translate": [0, 1, 0] } },
    { "primitive": "plane", "size": [8, 8], "transform": { "translate": [0, -1, 0] } },
    { "mesh": "tri.obj", "transform": { "translate": [0, 0, -2] } }
  ]
})";

// Where a section's keys are varied: a JSON pointer to the section's object,
// and overrides applied first (e.g. an orthographic camera for camera.height).
struct Context {
  std::string pointer;
  std::vector<std::string> setup = {};
};

const std::map<std::string, std::vector<Context>>& contexts() {
  static const std::map<std::string, std::vector<Context>> all = {
      {"image", {{"/image"}}},
      {"camera", {{"/camera"}, {"/camera", {"camera.projection=orthographic"}}}},
      {"render", {{"/render"}}},
      {"render.transparency", {{"/render/transparency"}}},
      {"materials.*", {{"/materials/m"}, {"/materials/glass"}}},
      {"lights[] ambient", {{"/lights/0"}}},
      {"lights[] point", {{"/lights/1"}}},
      {"lights[] spot", {{"/lights/2"}, {"/lights/4"}}},
      {"lights[] directional", {{"/lights/3"}}},
      {"lights[].shadow", {{"/lights/1/shadow"}, {"/lights/3/shadow"}, {"/lights/4/shadow"}}},
      {"lights[].area", {{"/lights/1/area"}}},
      {"objects[] sphere", {{"/objects/0"}}},
      {"objects[] torus", {{"/objects/1"}}},
      {"objects[] cylinder", {{"/objects/2"}}},
      {"objects[] cube", {{"/objects/3"}}},
      {"objects[] plane", {{"/objects/4"}}},
      {"objects[] mesh", {{"/objects/5", {"objects[5].alpha_mode=mask"}}}},
      {"objects[].transform", {{"/objects/1/transform"}, {"/objects/2/transform"}}},
      // Animation keys at time 0, so the values are the ones rendered.
      {"animation", {{"/animation"}}},
      {"camera.keys[]",
       {{"/camera/keys/0", {R"(camera.keys=[{"time": 0, "eye": [0, 2, 6], "target": [0, 0, 0], "up": [0, 1, 0],
                                             "fov_y": 45}])"}}}},
      {"camera.orbit", {{"/camera/orbit", {R"(camera={"orbit": {"center": [0, 0, 0], "radius": 6, "height": 2,
                                                                "turns": 1}})"}}}},
      {"lights[].keys[]",
       {{"/lights/2/keys/0", {R"(lights[2].keys=[{"time": 0, "position": [-2, 4, 2], "direction": [0.5, -1, -0.5],
                                                  "color": [1, 0.9, 0.8], "intensity": 1}])"}}}},
      {"objects[].transform.keys[]",
       {{"/objects/1/transform/keys/0",
         {R"(objects[1].transform.keys=[{"time": 0, "translate": [1, 0, 0], "rotate": [1, 0, 0, 30], "scale": 1}])"}}}},
  };
  return all;
}

// One numeric key in one context.
struct Target {
  std::string section;
  Context context;
  const jr::KeySpec* key;
  std::string where() const { return context.pointer + "/" + std::string(key->name); }
};

std::vector<Target> targets() {
  std::vector<Target> out;
  for (const scene_keys::Section& s : scene_keys::sections()) {
    const bool numeric = std::any_of(s.keys.begin(), s.keys.end(), [](const jr::KeySpec& k) { return k.is_numeric(); });
    if (!numeric)
      continue;
    const auto it = contexts().find(std::string(s.name));
    if (it == contexts().end()) {
      ADD_FAILURE() << "section '" << s.name << "' has numeric keys but no context in this test: add one";
      continue;
    }
    for (const Context& c : it->second)
      for (const jr::KeySpec& k : s.keys)
        if (k.is_numeric())
          out.push_back({std::string(s.name), c, &k});
  }
  return out;
}

// A value for one key: the whole value (a number), or one component of its array.
struct Mutation {
  const Target* target;
  int component = -1; // -1: the value itself (for a colour or a number-or-array, the number form)
  double value = 0;
  std::string text() const {
    std::ostringstream s;
    s << target->where() << (component >= 0 ? "[" + std::to_string(component) + "]" : "") << "=" << json(value).dump()
      << (target->context.setup.empty() ? "" : " (after " + target->context.setup[0] + ")");
    return s.str();
  }
};

void apply(json& doc, const Mutation& m) {
  for (const std::string& o : m.target->context.setup)
    apply_override(doc, o, "p.json");
  json& v = doc[json::json_pointer(m.target->context.pointer)][std::string(m.target->key->name)];
  const std::size_t count = m.target->key->kind == jr::ValueKind::colour ? 3 : m.target->key->count;
  if (count == 0 || (m.component < 0 && m.target->key->kind != jr::ValueKind::numbers)) {
    v = m.value;
    return;
  }
  if (m.component < 0) { // every component of an array-only key
    v = json::array_t(count, m.value);
    return;
  }
  if (!v.is_array()) // absent, or the number form of a colour or size: as an array
    v = json::array_t(count, v.is_number() ? v : json(1.0));
  v[std::size_t(m.component)] = m.value;
}

// The values every key gets: its bounds and the doubles just outside them,
// 0, and float's limits and the points where products of them overflow.
std::vector<double> special_values(const jr::KeySpec& k) {
  std::vector<double> v = {0.0,      -0.0,     1.0,     -1.0,     0.5,     FLT_MIN, FLT_TRUE_MIN,
                           FLT_MAX,  -FLT_MAX, DBL_MAX, -DBL_MAX, DBL_MIN, 1e-300,  1e300,
                           4.9e-324, 1e-45,    1e-30,   1e30,     1e38,    3.5e38,  1.8e19,
                           5.4e-20,  1e-7,     1e7,     1e15,     1e16,    1e18,    -1e18};
  for (const double bound : {k.range.lo, k.range.hi})
    if (std::isfinite(bound))
      v.insert(v.end(), {bound, std::nextafter(bound, -HUGE_VAL), std::nextafter(bound, HUGE_VAL), bound - 1, bound + 1,
                         bound + 0.5});
  return v;
}

// sign x a magnitude log-uniform over all positive doubles; integral for integer keys.
double random_value(std::mt19937_64& rng, const jr::KeySpec& k) {
  std::uniform_real_distribution<double> exponent(-323.3, 308.25), unit(0, 1);
  double v = std::pow(10.0, exponent(rng));
  if (!std::isfinite(v))
    v = DBL_MAX;
  if (k.kind == jr::ValueKind::integer) {
    v = std::floor(std::pow(2.0, unit(rng) * 40)); // 1 .. 2^40, log-uniform
    if (unit(rng) < 0.1)
      v += 0.5;
  }
  return unit(rng) < 0.25 ? -v : v;
}

int components(const jr::KeySpec& k) {
  return k.kind == jr::ValueKind::colour ? 3 : static_cast<int>(k.count);
}

Mutation random_mutation(std::mt19937_64& rng, const std::vector<Target>& all) {
  const Target& t = all[std::uniform_int_distribution<std::size_t>(0, all.size() - 1)(rng)];
  Mutation m{&t, -1, random_value(rng, *t.key)};
  const int n = components(*t.key);
  const bool whole =
      t.key->kind == jr::ValueKind::number || t.key->kind == jr::ValueKind::integer ||
      ((t.key->kind == jr::ValueKind::colour || t.key->kind == jr::ValueKind::number_or_numbers) && rng() % 3 == 0);
  if (!whole)
    m.component = std::uniform_int_distribution<int>(0, n - 1)(rng);
  return m;
}

// The work a render of the scene needs, roughly; a scene over the bound is
// only loaded (sizes and counts have their own tests; here they would only
// make renders slow, not non-finite). Shadow slots (a shadowed light's area
// samples) are unrolled in the shading kernels, whose compile time grows
// fast with them (64 slots: over a minute).
bool cheap_enough_to_render(const Scene& s) {
  double work = double(s.image.width) * s.image.height * s.render.samples;
  double triangles = 0;
  for (const Object& o : s.objects)
    triangles += double(o.mesh->triangles.size());
  work += triangles;
  int shadow_slots = 0;
  for (const Light& l : s.lights) {
    const int emitters = l.area ? l.area->samples : 1;
    if (l.shadow.method != ShadowMethod::none)
      shadow_slots += emitters;
    if (l.shadow.method == ShadowMethod::map)
      work += emitters * 6 * double(l.shadow.resolution) * l.shadow.resolution * l.shadow.pcf;
    if (l.shadow.method == ShadowMethod::volume)
      work += emitters * triangles * 30;
  }
  return work < 2e7 && shadow_slots <= 12;
}

struct Outcome {
  int accepted = 0, rendered = 0, rejected = 0, skipped_variants = 0;
  double slowest_seconds = 0;
  std::string slowest;
  std::vector<std::string> failures;
};

// Kernel programs the scene needs (file and -D flags), one string each.
std::vector<std::string> programs_of(const Scene& s) {
  std::vector<std::string> out;
  for (const PlannedProgram& p : make_feature_plan(s, PlanOptions{}).programs) {
    std::string id = p.file + " " + p.variant;
    for (const std::string& d : p.defines)
      id += " " + d;
    out.push_back(id);
  }
  return out;
}

class NumericKeys : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = test::scratch_dir("faults/NumericKeys");
    std::ofstream(dir_ / "tri.obj") << "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n";
    RenderOptions o;
    o.format = OutputFormat::float_rgb;
    renderer_ = std::make_unique<Renderer>(o);
  }

  void run(const std::vector<Mutation>& mutations, Outcome& out) {
    const auto t0 = std::chrono::steady_clock::now();
    std::string what = run_case(mutations, out);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > out.slowest_seconds) {
      out.slowest_seconds = s;
      out.slowest = what;
    }
  }

  // Loads (and renders) one case; returns its description.
  std::string run_case(const std::vector<Mutation>& mutations, Outcome& out) {
    json doc = json::parse(base_scene);
    std::string what;
    for (const Mutation& m : mutations) {
      apply(doc, m);
      what += (what.empty() ? "" : ", ") + m.text();
    }
    Scene scene;
    try {
      scene = load_scene_json(doc, dir_, "p.json");
    } catch (const SceneError& e) {
      const std::string message = e.what();
      ++out.rejected;
      if (message.find('\n') != std::string::npos || message.rfind("p.json: ", 0) != 0 || message.size() > 400)
        out.failures.push_back(what + ": rejected without a one-line message naming the file: " + message);
      return what;
    }
    ++out.accepted;
    if (!cheap_enough_to_render(scene) || !within_program_budget(scene, out))
      return what;
    try {
      const RenderResult image = renderer_->render(scene);
      ++out.rendered;
      const auto bad = std::count_if(image.rgb.begin(), image.rgb.end(), [](float v) { return !std::isfinite(v); });
      if (bad > 0)
        out.failures.push_back(what + ": accepted, but " + std::to_string(bad) + " of " +
                               std::to_string(image.rgb.size()) + " values are not finite");
    } catch (const std::exception& e) {
      out.failures.push_back(what + ": accepted, but the render failed: " + e.what());
    }
    return what;
  }

  // Values of some keys pick kernel variants (area samples set the number
  // of shadow slots, max_layers a resolve loop, a zero ks drops specular
  // code); each new program is compiled, up to 20 s on a cold PoCL cache.
  // Beyond the base scene's programs, CI compiles at most 4 more; a scene
  // that needs others is only loaded (counted in the report).
  bool within_program_budget(const Scene& scene, Outcome& out) {
    const std::vector<std::string> needed = programs_of(scene);
    std::size_t fresh = 0;
    for (const std::string& p : needed)
      fresh += compiled_.count(p) == 0;
    if (!compiled_.empty() && fresh > 0) {
      if (extra_programs_ + fresh > extra_program_budget_) {
        ++out.skipped_variants;
        return false;
      }
      extra_programs_ += fresh;
    }
    compiled_.insert(needed.begin(), needed.end());
    return true;
  }

  static void report(const std::string& name, const Outcome& out) {
    std::cout << "  " << name << ": " << out.accepted << " accepted (" << out.rendered << " rendered, "
              << out.skipped_variants << " not for a new kernel variant), " << out.rejected << " rejected, "
              << out.failures.size() << " failures; slowest case " << out.slowest_seconds << " s: " << out.slowest
              << "\n";
    std::size_t shown = 0;
    for (const std::string& f : out.failures)
      if (shown++ < 40)
        ADD_FAILURE() << f;
  }

  fs::path dir_;
  std::unique_ptr<Renderer> renderer_;
  std::set<std::string> compiled_;
  std::size_t extra_programs_ = 0;
  std::size_t extra_program_budget_ = std::getenv("CLRASTER_FUZZ_SECONDS") ? 1000 : 4;
};

TEST_F(NumericKeys, BaseSceneRendersFinite) {
  Outcome out;
  run({}, out);
  EXPECT_EQ(out.rendered, 1);
  report("base scene", out);
}

TEST_F(NumericKeys, EverySpecialValueOfEveryKey) {
  const std::vector<Target> all = targets();
  ASSERT_GT(all.size(), 40u);
  std::mt19937_64 rng(20261220);
  Outcome out;
  for (const Target& t : all)
    for (const double v : special_values(*t.key)) {
      const int n = components(*t.key);
      const int component = n == 0 ? -1 : static_cast<int>(rng() % (n + 1)) - 1; // -1: the number form
      const bool array_only = t.key->kind == jr::ValueKind::numbers;
      run({{&t, array_only && component < 0 ? 0 : component, v}}, out);
    }
  report("special values, " + std::to_string(all.size()) + " keys in context", out);
}

// A few at a time, systematically: every numeric key of a section at once at
// the same extreme (its upper bound, its smallest accepted magnitude, and
// float's limits), e.g. a light's colour and intensity both at their maximum.
TEST_F(NumericKeys, WholeSectionsAtTheirExtremes) {
  const std::vector<Target> all = targets();
  Outcome out;
  using Pick = double (*)(const jr::KeySpec&);
  const Pick picks[] = {
      [](const jr::KeySpec& k) { return std::min(k.range.hi, DBL_MAX); },
      [](const jr::KeySpec& k) { return k.range.lo > 0     ? k.range.lo
                                        : k.range.as_float ? FLT_MIN
                                                           : 4.9e-324; },
      [](const jr::KeySpec&) { return double(FLT_MAX); },
      [](const jr::KeySpec&) { return double(FLT_MIN); },
      [](const jr::KeySpec&) { return 1e15; },
      [](const jr::KeySpec&) { return -1e15; },
  };
  for (std::size_t first = 0; first < all.size();) {
    std::size_t end = first;
    while (end < all.size() && all[end].section == all[first].section &&
           all[end].context.pointer == all[first].context.pointer && all[end].context.setup == all[first].context.setup)
      ++end;
    for (const Pick pick : picks) {
      std::vector<Mutation> m;
      for (std::size_t i = first; i < end; ++i)
        m.push_back({&all[i], -1, pick(*all[i].key)});
      run(m, out);
    }
    first = end;
  }
  report("whole sections at their extremes", out);
}

TEST_F(NumericKeys, RandomValuesAloneAndAFewAtATime) {
  const std::vector<Target> all = targets();
  const char* env = std::getenv("CLRASTER_FUZZ_SECONDS");
  const double seconds = env ? std::atof(env) : 25.0;
  std::mt19937_64 rng(17);
  Outcome out;
  const auto t0 = std::chrono::steady_clock::now();
  int cases = 0;
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < seconds) {
    std::vector<Mutation> m;
    const int keys = cases % 2 == 0 ? 1 : 2 + static_cast<int>(rng() % 3); // alone, or 2 to 4 keys
    for (int i = 0; i < keys; ++i)
      m.push_back(random_mutation(rng, all));
    run(m, out);
    ++cases;
  }
  report(std::to_string(cases) + " random cases in " + std::to_string(int(seconds)) + " s", out);
}

} // namespace
} // namespace clr
