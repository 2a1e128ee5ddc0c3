// Specialised kernel variants are exact: a scene rendered with the variant the
// feature plan picks for it equals, bit for bit (float and 8-bit output), the
// same scene rendered with a more general variant, one where a feature's code
// is compiled in but contributes exactly nothing.
//
// Each case adds something to the scene that forces one or more -D defines on
// without changing the image, and the test first checks that the plan really
// gained exactly those defines (and that the renderer built shade.cl with
// them), so the comparison is between two different programs:
//   - a light of intensity 0 (CLR_HAS_SPOT, CLR_HAS_ATTENUATION, shadow code):
//     its contribution is (finite colour * finite attenuation) * 0 = +0 and
//     adding +0 leaves every other light's sum unchanged; a shadowed one adds
//     vis * 0 through a fused multiply-add, which is exact;
//   - an object behind the camera (CLR_HAS_SPECULAR, CLR_HAS_GOURAUD,
//     CLR_HAS_FLAT, CLR_HAS_PHONG, transparency programs): it is never
//     rasterised, but its material / shading model / alpha is in the scene.
//     It is added last, so the visible triangles keep their ids.
// With specular code on, ks = 0 materials add ks * spec = 0 * finite (ns > 0,
// so the power is finite); with attenuation code on, the default [0, 0, 1]
// evaluates mad(s, mad(s, 1, 0), 0) = s*s exactly, the default path's s*s.
#include "clraster/clraster.hpp"
#include "render/feature_plan.hpp"
#include "support/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <gtest/gtest.h>
#include <set>
#include <sstream>

namespace clr::test {
namespace {

using Strings = std::vector<std::string>;

enum class Models { phong, mixed, interpolated }; // phong only / phong+gouraud+flat / gouraud+flat

Material material(glm::vec3 kd, bool specular) {
  Material m;
  m.kd = kd;
  m.ka = kd * 0.3f;
  m.ks = glm::vec3(specular ? 0.5f : 0.0f);
  m.ns = 30;
  return m;
}

// A floor, a sphere, a torus and a cube under ambient, a point and a
// directional light (default attenuation, no shadows), 96x64.
Scene base_scene(Models models, bool specular, Reflection reflection = Reflection::phong) {
  Scene s = empty_scene(96, 64);
  s.camera.eye = {0.5, 2.2, 4.5};
  s.camera.target = {0, 0.4, 0};
  s.render.reflection = reflection;
  Shading a = models == Models::interpolated ? Shading::gouraud : Shading::phong;
  Shading b = models == Models::phong ? Shading::phong : Shading::gouraud;
  Shading c = models == Models::phong ? Shading::phong : Shading::flat;
  add_object(s, make_plane(6, 6), add_material(s, material({0.5f, 0.55f, 0.6f}, specular)), glm::dmat4(1.0), a);
  add_object(s, make_sphere(0.6, 24, 12), add_material(s, material({0.8f, 0.3f, 0.2f}, specular)),
             glm::translate(glm::dmat4(1.0), {-0.9, 0.6, 0}), b);
  add_object(s, make_torus(0.5, 0.18, 24, 12), add_material(s, material({0.2f, 0.7f, 0.3f}, specular)),
             glm::translate(glm::dmat4(1.0), {0.9, 0.35, 0.3}), c);
  add_object(s, make_cube({0.6, 0.6, 0.6}), add_material(s, material({0.3f, 0.4f, 0.9f}, specular)),
             glm::translate(glm::dmat4(1.0), {0.1, 0.3, -1.0}), a);
  s.lights.push_back(ambient_light(0.1f));
  s.lights.push_back(point_light({2, 3, 2}, 12.0f));
  s.lights.push_back(directional_light({-1, -2, -1}, 0.6f));
  return s;
}

// Behind the camera (eye at z = 4.5 looking towards -z): never rasterised.
void add_hidden_object(Scene& s, Material m, Shading shading) {
  Object& o = add_object(s, make_sphere(0.3, 8, 4), add_material(s, m), glm::translate(glm::dmat4(1.0), {0, 2.2, 9.0}),
                         shading);
  o.casts_shadows = false;
}

Light dark(Light l) {
  l.intensity = 0.0f;
  return l;
}

Light dark_spot() {
  Light l;
  l.type = LightType::spot;
  l.position = {0.3, 3.5, 0.5};
  l.direction = glm::normalize(glm::dvec3(-0.1, -1, -0.1)); // at the objects: its code runs, times 0
  l.cutoff_deg = 35;
  l.exponent = 3;
  return dark(l);
}

Light dark_shadowed(ShadowMethod method) {
  Light l = dark(directional_light({-0.5, -2, -0.7}, 1.0f));
  l.shadow.method = method;
  l.shadow.resolution = 64;
  l.shadow.plane = {0, 1, 0, 0};
  return l;
}

struct VariantCase {
  std::string name;
  std::function<Scene()> base;
  std::function<void(Scene&)> widen; // forces `extra` defines on, changes no pixel
  Strings extra;                     // defines shade.cl gains
  Strings extra_programs = {};       // programs the widened plan gains
};

const PlannedProgram* find_program(const FeaturePlan& p, const std::string& file) {
  for (const PlannedProgram& prog : p.programs)
    if (prog.file == file)
      return &prog;
  return nullptr;
}

Strings sorted(Strings v) {
  std::sort(v.begin(), v.end());
  return v;
}

std::vector<VariantCase> variant_cases() {
  auto base = [](Models m, bool specular = true) { return [m, specular] { return base_scene(m, specular); }; };
  std::vector<VariantCase> c;
  c.push_back({"SpotCodeWithADarkSpot",
               base(Models::mixed),
               [](Scene& s) { s.lights.push_back(dark_spot()); },
               {"CLR_HAS_SPOT"}});
  c.push_back({"AttenuationCodeWithADarkAttenuatedLight",
               base(Models::mixed),
               [](Scene& s) {
                 Light l = dark(point_light({-2, 3, 1}, 1.0f));
                 l.attenuation = {1, 0.5, 0.25};
                 s.lights.push_back(l);
               },
               {"CLR_HAS_ATTENUATION"}});
  c.push_back({"SpecularCodeWithAHiddenShinyObject",
               base(Models::mixed, false),
               [](Scene& s) { add_hidden_object(s, material(glm::vec3(0.5f), true), Shading::phong); },
               {"CLR_HAS_SPECULAR"}});
  c.push_back({"BlinnSpecularCodeWithAHiddenShinyObject",
               [] { return base_scene(Models::mixed, false, Reflection::blinn_phong); },
               [](Scene& s) { add_hidden_object(s, material(glm::vec3(0.5f), true), Shading::phong); },
               {"CLR_HAS_SPECULAR", "CLR_BLINN"}});
  c.push_back({"GouraudCodeWithAHiddenGouraudObject",
               base(Models::phong),
               [](Scene& s) { add_hidden_object(s, material(glm::vec3(0.5f), true), Shading::gouraud); },
               {"CLR_HAS_GOURAUD"}});
  c.push_back({"FlatCodeWithAHiddenFlatObject",
               base(Models::phong),
               [](Scene& s) { add_hidden_object(s, material(glm::vec3(0.5f), true), Shading::flat); },
               {"CLR_HAS_FLAT"}});
  c.push_back({"PhongCodeWithAHiddenPhongObject",
               base(Models::interpolated),
               [](Scene& s) { add_hidden_object(s, material(glm::vec3(0.5f), true), Shading::phong); },
               {"CLR_HAS_PHONG"}});
  c.push_back({"ShadowMapCodeWithADarkShadowedLight",
               base(Models::mixed),
               [](Scene& s) { s.lights.push_back(dark_shadowed(ShadowMethod::map)); },
               {"CLR_HAS_SHADOWS", "CLR_SHADOW_SLOTS=1", "CLR_HAS_SHADOW_MAP", "CLR_COLOR_SETS=2"}});
  c.push_back({"ShadowVolumeCodeWithADarkShadowedLight",
               base(Models::mixed),
               [](Scene& s) { s.lights.push_back(dark_shadowed(ShadowMethod::volume)); },
               {"CLR_HAS_SHADOWS", "CLR_SHADOW_SLOTS=1", "CLR_HAS_SHADOW_VOLUME", "CLR_COLOR_SETS=2"}});
  c.push_back({"PlanarShadowCodeWithADarkShadowedLight",
               base(Models::mixed),
               [](Scene& s) { s.lights.push_back(dark_shadowed(ShadowMethod::planar)); },
               {"CLR_HAS_SHADOWS", "CLR_SHADOW_SLOTS=1", "CLR_HAS_PLANAR_SHADOW", "CLR_COLOR_SETS=2"}});
  auto hidden_glass = [](Transparency t) {
    return [t](Scene& s) {
      s.render.transparency = t;
      Material m = material(glm::vec3(0.5f), true);
      m.alpha = 0.5f;
      add_hidden_object(s, m, Shading::phong);
    };
  };
  c.push_back({"LinkedListProgramsWithHiddenGlass",
               base(Models::mixed),
               hidden_glass(Transparency::linked_list),
               {},
               {"oit_insert.cl", "resolve.cl"}});
  c.push_back({"SortedProgramsWithHiddenGlass",
               base(Models::mixed),
               hidden_glass(Transparency::sorted),
               {},
               {"oit_sorted.cl"}});
  c.push_back({"WeightedProgramsWithHiddenGlass",
               base(Models::mixed),
               hidden_glass(Transparency::weighted),
               {},
               {"oit_weighted.cl"}});
  // The general variant: every light type, attenuation, specular (Blinn),
  // every shading model and shadow method, linked lists; against the phong-only,
  // point+directional, matte scene's own specialised variant.
  c.push_back({"EverythingOnAgainstTheSpecialisedVariant",
               [] { return base_scene(Models::phong, false, Reflection::blinn_phong); },
               [hidden_glass](Scene& s) {
                 s.lights.push_back(dark_spot());
                 Light att = dark(point_light({-2, 3, 1}, 1.0f));
                 att.attenuation = {1, 0.5, 0.25};
                 s.lights.push_back(att);
                 s.lights.push_back(dark_shadowed(ShadowMethod::map));
                 s.lights.push_back(dark_shadowed(ShadowMethod::volume));
                 s.lights.push_back(dark_shadowed(ShadowMethod::planar));
                 add_hidden_object(s, material(glm::vec3(0.5f), true), Shading::gouraud);
                 add_hidden_object(s, material(glm::vec3(0.5f), true), Shading::flat);
                 hidden_glass(Transparency::linked_list)(s);
               },
               {"CLR_HAS_SPOT", "CLR_HAS_ATTENUATION", "CLR_HAS_SPECULAR", "CLR_BLINN", "CLR_HAS_GOURAUD",
                "CLR_HAS_FLAT", "CLR_HAS_SHADOWS", "CLR_SHADOW_SLOTS=3", "CLR_HAS_SHADOW_MAP", "CLR_HAS_SHADOW_VOLUME",
                "CLR_HAS_PLANAR_SHADOW", "CLR_COLOR_SETS=4"},
               {"oit_insert.cl", "resolve.cl"}});
  return c;
}

void PrintTo(const VariantCase& c, std::ostream* os) {
  *os << c.name;
}

struct Rendered {
  RenderResult image;
  Strings programs; // CompileStats::programs
};

Rendered render_with(const Scene& s, OutputFormat format) {
  RenderOptions o;
  o.format = format;
  Renderer r(o);
  Rendered out;
  out.image = r.render(s);
  out.programs = r.stats().compile.programs;
  return out;
}

// "N of M values differ, first at i: a vs b" or "" when bit-identical.
template <class T> std::string difference(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size())
    return "sizes " + std::to_string(a.size()) + " vs " + std::to_string(b.size());
  std::size_t n = 0, first = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(T)) != 0 && n++ == 0)
      first = i;
  if (!n)
    return "";
  std::ostringstream s;
  s.precision(9);
  s << n << " of " << a.size() << " values differ, first at " << first << " (pixel " << first / 3 << "): " << +a[first]
    << " vs " << +b[first];
  return s.str();
}

class PlanVariants : public ::testing::TestWithParam<VariantCase> {};

TEST_P(PlanVariants, GeneralVariantRendersTheSpecialisedImageBitForBit) {
  const VariantCase& c = GetParam();
  Scene narrow = c.base();
  Scene wide = narrow;
  c.widen(wide);

  // The widened scene's plan has exactly the extra defines (and programs).
  FeaturePlan pn = make_feature_plan(narrow), pw = make_feature_plan(wide);
  Strings want = pn.program("shade.cl").defines;
  for (const std::string& d : c.extra) {
    EXPECT_EQ(std::count(want.begin(), want.end(), d), 0) << d << " already in the specialised plan";
    want.push_back(d);
  }
  ASSERT_EQ(sorted(pw.program("shade.cl").defines), sorted(want)) << pw.describe();
  for (const std::string& file : c.extra_programs) {
    EXPECT_EQ(find_program(pn, file), nullptr) << file;
    EXPECT_NE(find_program(pw, file), nullptr) << file;
  }

  for (OutputFormat format : {OutputFormat::float_rgb, OutputFormat::rgb8}) {
    SCOPED_TRACE(format == OutputFormat::rgb8 ? "rgb8" : "float");
    Rendered a = render_with(narrow, format), b = render_with(wide, format);
    // The renderer built shade.cl with the extra defines.
    bool found = false;
    for (const std::string& line : b.programs)
      if (line.rfind("shade.cl [", 0) == 0) {
        found = true;
        for (const std::string& d : c.extra)
          EXPECT_NE(line.find(d), std::string::npos) << line;
      }
    EXPECT_TRUE(found || c.extra.empty());
    if (format == OutputFormat::rgb8)
      EXPECT_EQ(difference(a.image.rgb8, b.image.rgb8), "");
    else
      EXPECT_EQ(difference(a.image.rgb, b.image.rgb), "");
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, PlanVariants, ::testing::ValuesIn(variant_cases()),
                         [](const ::testing::TestParamInfo<VariantCase>& i) { return i.param.name; });

// The scenes are not degenerate: the base image has lit, varied pixels, the
// specular highlight is really there when ks > 0, and the dark lights would
// light visible pixels (else "contributes nothing" would be vacuous).
TEST(PlanVariants, BaseScenesAreLitAndSpecularMatters) {
  Rendered matte = render_with(base_scene(Models::mixed, false), OutputFormat::float_rgb);
  Rendered shiny = render_with(base_scene(Models::mixed, true), OutputFormat::float_rgb);
  std::set<float> values(matte.image.rgb.begin(), matte.image.rgb.end());
  EXPECT_GT(values.size(), 500u);
  EXPECT_NE(difference(matte.image.rgb, shiny.image.rgb), "");
  // The dark lights are aimed at the visible objects: lit, they change the image.
  Scene spot = base_scene(Models::mixed, true), shadowed = spot;
  spot.lights.push_back(dark_spot());
  spot.lights.back().intensity = 3.0f;
  shadowed.lights.push_back(dark_shadowed(ShadowMethod::map));
  shadowed.lights.back().intensity = 1.0f;
  EXPECT_NE(difference(shiny.image.rgb, render_with(spot, OutputFormat::float_rgb).image.rgb), "");
  EXPECT_NE(difference(shiny.image.rgb, render_with(shadowed, OutputFormat::float_rgb).image.rgb), "");
}

// The plan is the whole truth about compilation: the renderer builds exactly
// the programs (file and defines) the plan lists, no more and no fewer, for a
// plain scene, one with every shadow method, transparency, and a geometric AOV.
TEST(PlanVariants, RendererBuildsExactlyThePlannedPrograms) {
  struct Case {
    std::string name, aov;
    std::function<Scene()> scene;
  };
  auto every_shadow = [] {
    Scene s = base_scene(Models::mixed, true);
    for (ShadowMethod m : {ShadowMethod::map, ShadowMethod::volume, ShadowMethod::planar}) {
      s.lights.push_back(dark_shadowed(m));
      s.lights.back().intensity = 0.5f;
    }
    return s;
  };
  std::vector<Case> cases = {
      {"phong", "", [] { return base_scene(Models::phong, true); }},
      {"every shadow method", "", every_shadow},
      {"every shadow method, normal AOV", "normal", every_shadow},
      {"linked-list transparency", "",
       [] {
         Scene s = base_scene(Models::mixed, true);
         s.render.transparency = Transparency::linked_list;
         Material glass = material(glm::vec3(0.4f), false);
         glass.alpha = 0.5f;
         add_object(s, make_sphere(0.5, 12, 6), add_material(s, glass), glm::translate(glm::dmat4(1.0), {0, 0.5, 1}));
         return s;
       }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Scene scene = c.scene();
    FeaturePlan plan = make_feature_plan(scene, PlanOptions{c.aov});
    std::set<std::string> planned, built;
    for (const PlannedProgram& p : plan.programs) {
      std::string label = p.file;
      for (std::size_t k = 0; k < p.defines.size(); ++k)
        label += (k ? " " : " [") + p.defines[k];
      planned.insert(label + (p.defines.empty() ? "" : "]"));
    }
    RenderOptions o;
    o.aov = c.aov;
    Renderer r(o);
    r.render(scene);
    for (std::string line : r.stats().compile.programs) { // "LABEL built|disk-hit N ms"
      for (int token = 0; token < 3; ++token)
        line.erase(line.rfind(' '));
      built.insert(line);
    }
    EXPECT_EQ(built, planned) << plan.describe();
  }
}

} // namespace
} // namespace clr::test
