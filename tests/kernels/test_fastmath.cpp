// The float16 helpers that replace PoCL's slow library calls (lib/fastmath.clh),
// through a probe kernel, against double precision on the host: x^e by
// repeated squaring (integer e up to CLR_POW_SQUARING_MAX shared by all lanes)
// and by the exp2/log2 polynomials (every other e).
#include "support/cl_fixture.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <random>

namespace clr::test {
namespace {

class FastMathTest : public ClTest {
protected:
  // Runs kernel `name` (x, e, out, blocks) over xs padded to a multiple of 16.
  std::vector<float> run(const char* name, std::vector<float> xs, float exponent) {
    std::size_t count = xs.size();
    xs.resize((count + 15) / 16 * 16, 1.0f);
    DeviceBuffer<float> b_x("x"), b_out("out");
    upload(b_x, xs);
    b_out.reserve(ctx(), xs.size());
    cl::Kernel k = cache().kernel("probe/fastmath_probe.cl", {}, name);
    cl_uint blocks = cl_uint(xs.size() / 16);
    set_args(k, b_x.buffer(), exponent, b_out.buffer(), blocks);
    Launcher l(queue());
    l.launch("probe", k, cl::NDRange(blocks), cl::NDRange(1));
    l.collect();
    std::vector<float> out = download(b_out, xs.size());
    out.resize(count);
    return out;
  }
};

TEST_F(FastMathTest, PowerBySquaringMatchesDoubleOnEveryExponentPath) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> xs = {0.0f,   1.0f,   1e-30f, 0.5f,  std::nextafter(1.0f, 0.0f), 1.0f - 1e-7f, 1e-3f,
                           1e-10f, 1e-20f, 1e-37f, 1e-40f /* denormal */};
  for (int i = 0; i < 4000; ++i)
    xs.push_back(i % 2 ? u(rng) : 1.0f - 1e-3f * u(rng)); // near 1, where large exponents are not tiny
  // Integers 0..128 square; 12.5, 129, 4096 and 1e6 take exp2/log2.
  for (float e : {0.0f, 1.0f, 2.0f, 3.0f, 10.0f, 48.0f, 90.0f, 127.0f, 128.0f, 12.5f, 129.0f, 4096.0f, 1e6f}) {
    std::vector<float> got = run("powr_uniform_probe", xs, e);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      double want = e == 0.0f ? 1.0 : std::pow(double(xs[i]), double(e));
      // Squaring: each rounding (2^-24) is raised to the rest of the power,
      // so about e * 6e-8 at worst; exp2/log2: log2's absolute error (3e-8)
      // times e, plus exp2's 1e-7.
      bool squared = e <= 128.0f && e == std::floor(e);
      double tol = squared ? 2e-7 + 6e-8 * e : 1.5e-6 + 4e-8 * e;
      // Squaring flushes bases whose power is below 2^-60 to 0 (so no step
      // is denormal): an absolute 2^-60 on top.
      double flushed = squared ? std::ldexp(1.0, -60) : 2e-19;
      ASSERT_NEAR(got[i], want, tol * want + flushed) << "x = " << xs[i] << " e = " << e;
      ASSERT_TRUE(std::isfinite(got[i]));
      ASSERT_TRUE(got[i] == 0.0f || got[i] >= std::numeric_limits<float>::min())
          << "denormal result at x = " << xs[i] << " e = " << e;
    }
  }
}

} // namespace
} // namespace clr::test
