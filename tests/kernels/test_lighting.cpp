// The shading equation's per-light term (lib/lighting.clh, through a probe
// kernel) against the reference's double-precision evaluation
// (host/reference/lighting.cpp), case by case: every light type, attenuation,
// spot cone and exponent, Phong and Blinn-Phong, extreme exponents, a light
// behind or on the surface.
#include "reference/lighting.hpp"
#include "render/view_setup.hpp"
#include "support/cl_fixture.hpp"

#include <gtest/gtest.h>
#include <random>

namespace clr::test {
namespace {

struct Case {
  glm::vec3 p, n, v;
  std::uint32_t material;
};

struct ProbeResult {
  std::vector<glm::vec3> got;
};

class LightingTest : public ClTest {
protected:
  std::vector<glm::vec3> run(const Light& light, bool blinn, const std::vector<Material>& mats,
                             const std::vector<Case>& cases) {
    std::size_t n = (cases.size() + 15) / 16 * 16;
    std::vector<float> items(9 * n, 0.0f);
    std::vector<std::uint32_t> item_mat(n, 0);
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const Case& c = cases[i];
      for (int k = 0; k < 3; ++k) {
        items[9 * i + k] = c.p[k];
        items[9 * i + 3 + k] = c.n[k];
        items[9 * i + 6 + k] = c.v[k];
      }
      item_mat[i] = c.material;
    }
    Scene s;
    s.lights.push_back(light);
    for (const Material& m : mats)
      s.materials.push_back(m);
    LightSetup ls = light_setup(s, glm::dmat4(1.0)); // identity view: world == view space
    std::vector<clr_Material> dm;
    for (const Material& m : mats) {
      clr_Material d{};
      for (int c = 0; c < 3; ++c)
        d.ka[c] = m.ka[c], d.kd[c] = m.kd[c], d.ks[c] = m.ks[c], d.ke[c] = m.ke[c];
      d.ns = m.ns;
      d.alpha = 1;
      dm.push_back(d);
    }
    DeviceBuffer<float> b_items("items"), b_out("out");
    DeviceBuffer<std::uint32_t> b_mat("item_material");
    DeviceBuffer<clr_Material> b_mats("materials");
    DeviceBuffer<clr_Light> b_lights("lights");
    upload(b_items, items);
    upload(b_mat, item_mat);
    upload(b_mats, dm);
    upload(b_lights, ls.lights);
    b_out.reserve(ctx(), 3 * n);
    std::vector<std::string> defines = {"CLR_HAS_POINT", "CLR_HAS_SPOT", "CLR_HAS_DIRECTIONAL", "CLR_HAS_SPECULAR",
                                        "CLR_HAS_ATTENUATION"};
    if (blinn)
      defines.push_back("CLR_BLINN");
    cl::Kernel k = cache().kernel("probe/lighting_probe.cl", defines, "lighting_probe");
    set_args(k, b_items.buffer(), b_mat.buffer(), b_mats.buffer(), b_lights.buffer(), cl_uint(0), b_out.buffer(),
             cl_uint(n / 16));
    Launcher l(queue());
    l.launch("probe", k, cl::NDRange(n / 16), cl::NDRange(1));
    l.collect();
    std::vector<float> out = download(b_out, 3 * n);
    std::vector<glm::vec3> got;
    for (std::size_t i = 0; i < cases.size(); ++i)
      got.emplace_back(out[i], out[n + i], out[2 * n + i]);
    return got;
  }

  // Checks every case against the double evaluation with a tolerance that
  // grows with the exponent (a float dot product's rounding, raised to ns).
  void check(const Light& light, bool blinn, const std::vector<Material>& mats, const std::vector<Case>& cases) {
    std::vector<glm::vec3> got = run(light, blinn, mats, cases);
    Scene s;
    s.lights.push_back(light);
    ref::LightSet set = ref::expand_lights(s, 0);
    ASSERT_EQ(set.emitters.size(), 1u);
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const Case& c = cases[i];
      const Material& m = mats[c.material];
      ref::LightTerms t = ref::light_terms(set.emitters[0], glm::dvec3(c.p), glm::dvec3(c.n), glm::dvec3(c.v), m.ns,
                                           blinn ? Reflection::blinn_phong : Reflection::phong, 1e-6);
      glm::dvec3 want = glm::dvec3(m.kd) * t.diffuse + glm::dvec3(m.ks) * t.specular;
      double tol = 2e-5 + 3e-7 * std::max(1.0, double(m.ns));
      for (int k = 0; k < 3; ++k) {
        ASSERT_TRUE(std::isfinite(got[i][k])) << "case " << i;
        ASSERT_NEAR(got[i][k], want[k], tol * std::max(1.0, std::abs(want[k])))
            << "case " << i << " channel " << k << " ns " << m.ns;
      }
    }
  }
};

std::vector<Material> materials() {
  std::vector<Material> mats;
  for (float ns : {0.0f, 1.0f, 5.0f, 32.0f, 500.0f, 1e4f, 1e6f}) {
    Material m;
    m.kd = glm::vec3(0.7f, 0.5f, 0.3f);
    m.ks = glm::vec3(0.4f, 0.6f, 0.9f);
    m.ns = ns;
    mats.push_back(m);
  }
  return mats;
}

// Random surface points near the origin with normals facing anywhere
// (including away from the light) and view vectors on the normal's side.
std::vector<Case> random_cases(int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Case> cases;
  for (int i = 0; i < count; ++i) {
    Case c;
    c.p = glm::vec3(u(rng), u(rng), u(rng)) * 2.0f;
    c.n = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0, 0.3f, 0));
    c.v = glm::normalize(c.n + glm::vec3(u(rng), u(rng), u(rng)) * 0.8f);
    c.material = std::uint32_t(i % 7);
    cases.push_back(c);
  }
  return cases;
}

// Cases where v is the mirror of l: v.r = 1 and n.h = 1, the peak of every exponent.
std::vector<Case> mirror_cases(const glm::vec3& light_pos) {
  std::vector<Case> cases;
  for (std::uint32_t m = 0; m < 7; ++m) {
    Case c;
    c.p = glm::vec3(0.2f, -1.0f, 0.1f);
    c.n = glm::vec3(0, 1, 0);
    glm::vec3 l = glm::normalize(light_pos - c.p);
    c.v = glm::normalize(2.0f * glm::dot(c.n, l) * c.n - l);
    c.material = m;
    cases.push_back(c);
  }
  return cases;
}

// The same cases with one material per block of 16, as where every sample of
// a block lies on one object: the specular power then takes the repeated-
// squaring path (lib/fastmath.clh clr_powr_uniform) for integer ns up to
// CLR_POW_SQUARING_MAX = 128, and exp2/log2 for fractions and above it.
std::vector<Case> one_material_per_block(std::vector<Case> cases, std::size_t material_count) {
  for (std::size_t i = 0; i < cases.size(); ++i)
    cases[i].material = std::uint32_t((i / 16) % material_count);
  return cases;
}

TEST_F(LightingTest, PointLightInverseSquare) {
  Light l;
  l.type = LightType::point;
  l.position = {0.5, 3.0, 1.0};
  l.color = {1.0f, 0.8f, 0.6f};
  l.intensity = 7;
  for (bool blinn : {false, true}) {
    check(l, blinn, materials(), random_cases(400, 1));
    check(l, blinn, materials(), mirror_cases(glm::vec3(l.position)));
  }
}

TEST_F(LightingTest, OneMaterialPerBlockAgreesOnEveryExponentPath) {
  std::vector<Material> mats = materials(); // 0 .. 32 squared; 500, 1e4, 1e6 by exp2/log2
  for (float ns : {12.5f, 48.0f, 128.0f, 129.0f}) {
    Material m = mats[1];
    m.ns = ns;
    mats.push_back(m);
  }
  Light l;
  l.type = LightType::point;
  l.position = {0.5, 3.0, 1.0};
  l.intensity = 7;
  std::vector<Case> mirror;
  std::vector<Case> peaks = mirror_cases(glm::vec3(l.position)); // materials 0 .. 6
  for (std::uint32_t m = 0; m < mats.size(); ++m)
    for (int k = 0; k < 16; ++k) {
      Case c = peaks[0];
      c.material = m;
      mirror.push_back(c);
    }
  for (bool blinn : {false, true}) {
    check(l, blinn, mats, one_material_per_block(random_cases(int(64 * mats.size()), 11), mats.size()));
    check(l, blinn, mats, mirror); // 16 copies per material: uniform blocks at the peak of each exponent
  }
}

TEST_F(LightingTest, PointLightGeneralAttenuation) {
  Light l;
  l.type = LightType::point;
  l.position = {-1.0, 2.0, 0.5};
  l.attenuation = {0.5, 0.3, 0.2};
  l.intensity = 3;
  check(l, false, materials(), random_cases(300, 2));
}

TEST_F(LightingTest, DirectionalLight) {
  Light l;
  l.type = LightType::directional;
  l.direction = {-1, -2, -0.5};
  l.color = {0.3f, 0.6f, 1.0f};
  for (bool blinn : {false, true})
    check(l, blinn, materials(), random_cases(300, 3));
}

TEST_F(LightingTest, SpotLightConeAndExponent) {
  for (double exponent : {0.0, 1.0, 16.0, 200.0}) {
    Light l;
    l.type = LightType::spot;
    l.position = {0.0, 3.0, 0.0};
    l.direction = {0.2, -1.0, 0.1};
    l.cutoff_deg = 35;
    l.exponent = exponent;
    l.intensity = 9;
    check(l, false, materials(), random_cases(300, 4));
  }
}

TEST_F(LightingTest, SpotExactlyAtCutoffIsInside) {
  // cutoff 90: the cone is the half-space below the light; a point exactly at
  // 90 degrees (cos phi = 0 exactly) is inside, and with exponent 0 lit fully.
  Light l;
  l.type = LightType::spot;
  l.position = {0.0, 0.0, 0.0};
  l.direction = {0.0, -1.0, 0.0};
  l.cutoff_deg = 90;
  l.intensity = 1;
  Case c{{2.0f, 0.0f, 0.0f}, {-1.0f, 0.0f, 0.0f}, {-1.0f, 0.0f, 0.0f}, 0};
  std::vector<Material> mats = materials();
  std::vector<glm::vec3> got = run(l, false, mats, {c});
  // n.l = 1, distance 2: kd * I / 4, plus ks * 1 (v = r).
  EXPECT_FLOAT_EQ(got[0].x, (0.7f + 0.4f) / 4.0f);
  check(l, false, mats, {c});
}

TEST_F(LightingTest, LightBehindTheSurfaceGivesNothing) {
  Light l;
  l.type = LightType::point;
  l.position = {0.0, -3.0, 0.0};
  l.intensity = 10;
  std::vector<Case> cases;
  for (std::uint32_t m = 0; m < 7; ++m)
    cases.push_back({{0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.6f, 0.8f}, m});
  for (bool blinn : {false, true})
    for (const glm::vec3& c : run(l, blinn, materials(), cases))
      EXPECT_EQ(c, glm::vec3(0.0f));
}

TEST_F(LightingTest, LightInTheTangentPlaneGivesNothing) {
  Light l;
  l.type = LightType::point;
  l.position = {3.0, 0.0, 0.0};
  std::vector<Case> cases = {{{0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, 0}};
  EXPECT_EQ(run(l, false, materials(), cases)[0], glm::vec3(0.0f));
}

TEST_F(LightingTest, LightOnTheSurfaceIsFiniteAndHeadOn) {
  // Distance 0 with inverse-square attenuation: the distance is clamped to
  // CLR_MIN_LIGHT_DISTANCE (1e-6) and l = n, so the result is finite: kd/1e-12 + ks.
  Light l;
  l.type = LightType::point;
  l.position = {1.0, 1.0, 1.0};
  std::vector<Case> cases = {{{1.0f, 1.0f, 1.0f}, {0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}, 3}};
  glm::vec3 got = run(l, false, materials(), cases)[0];
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(std::isfinite(got[k]));
    EXPECT_GT(got[k], 1e10f);
  }
}

TEST_F(LightingTest, BlinnEqualsPhongWhereTheyMustAgree) {
  // At the mirror direction both specular bases are exactly 1.
  Light l;
  l.type = LightType::point;
  l.position = {1.0, 2.0, 0.5};
  std::vector<Case> cases = mirror_cases(glm::vec3(l.position));
  std::vector<glm::vec3> phong = run(l, false, materials(), cases);
  std::vector<glm::vec3> blinn = run(l, true, materials(), cases);
  for (std::size_t i = 0; i < cases.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(phong[i][k], blinn[i][k], 1e-4f * std::max(1.0f, phong[i][k])) << "ns case " << i;
}

} // namespace
} // namespace clr::test
