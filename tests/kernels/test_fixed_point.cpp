// 64-bit fixed-point values to float (lib/fixed_point.clh, fixed_to_floatL):
// the raster's depths and setup's 1 / area come from these conversions, so
// they must round exactly as a direct conversion does, on both kinds of CPU.
// Through a probe kernel, against the host's correctly rounded conversion:
// the device's own way, and the AVX2 way through a double on every host (so
// an AVX-512 host checks the code its AVX2 peers run).
#include "support/cl_fixture.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <random>

namespace clr::test {
namespace {

class FixedPointTest : public ClTest {
protected:
  bool device_has_doubles() {
    return cl_env().device.device().getInfo<CL_DEVICE_EXTENSIONS>().find("cl_khr_fp64") != std::string::npos;
  }

  std::vector<float> run(const char* name, std::vector<std::int64_t> xs) {
    const std::size_t count = xs.size();
    xs.resize((count + 15) / 16 * 16, 0);
    std::vector<cl_long> in(xs.begin(), xs.end());
    DeviceBuffer<cl_long> b_x("x");
    DeviceBuffer<float> b_out("out");
    upload(b_x, in);
    b_out.reserve(ctx(), in.size());
    cl::Kernel k = cache().kernel("probe/fixed_point_probe.cl", {}, name);
    const cl_uint blocks = cl_uint(in.size() / 16);
    set_args(k, b_x.buffer(), b_out.buffer(), blocks);
    Launcher l(queue());
    l.launch("probe", k, cl::NDRange(blocks), cl::NDRange(1));
    l.collect();
    std::vector<float> out = download(b_out, in.size());
    out.resize(count);
    return out;
  }

  // The range the renderer converts (|x| < 2^51: edge values and doubled
  // areas inside the guard band are under 2^50), with the cases rounding
  // can get wrong: exact ties (to even), one above and below them, powers of
  // two and their neighbours, at every magnitude; and random values.
  static std::vector<std::int64_t> inputs() {
    std::vector<std::int64_t> xs = {0, 1, -1, 2, 3, 16777215, 16777216, 16777217, 16777218, 16777219};
    for (int bits = 24; bits <= 50; ++bits) {
      const std::int64_t p = std::int64_t{1} << bits, half_ulp = std::int64_t{1} << (bits - 24);
      for (std::int64_t base : {p, p + 2 * half_ulp, p + 6 * half_ulp, 2 * p - 2 * half_ulp})
        for (std::int64_t d : {-half_ulp - 1, -half_ulp, -half_ulp + 1, std::int64_t{-1}, std::int64_t{0},
                               std::int64_t{1}, half_ulp - 1, half_ulp, half_ulp + 1})
          for (std::int64_t sign : {std::int64_t{1}, std::int64_t{-1}})
            xs.push_back(sign * (base + d));
    }
    const std::int64_t top = (std::int64_t{1} << 51) - 1;
    for (std::int64_t x : {top, -top, top - 1, -top + 1})
      xs.push_back(x);
    std::mt19937_64 rng(11);
    for (int i = 0; i < 20000; ++i) {
      const int bits = int(rng() % 51); // magnitudes 2^0 .. 2^51
      std::int64_t x = std::int64_t(rng() & ((std::uint64_t{1} << bits) | ((std::uint64_t{1} << bits) - 1)));
      x = std::min(x, top);
      xs.push_back(rng() & 1 ? x : -x);
    }
    return xs;
  }

  void expect_rounded_as_the_host(const char* kernel) {
    const std::vector<std::int64_t> xs = inputs();
    const std::vector<float> got = run(kernel, xs);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const float want = static_cast<float>(xs[i]); // IEEE round to nearest even
      ASSERT_EQ(std::bit_cast<std::uint32_t>(got[i]), std::bit_cast<std::uint32_t>(want))
          << kernel << ": x = " << xs[i] << " gave " << got[i] << ", want " << want;
    }
  }
};

TEST_F(FixedPointTest, DeviceConversionRoundsAsTheHostDoes) {
  expect_rounded_as_the_host("fixed_to_float_probe");
}

TEST_F(FixedPointTest, ConversionThroughADoubleRoundsAsTheHostDoes) {
  if (!device_has_doubles())
    GTEST_SKIP() << "the device has no cl_khr_fp64: fixed_to_floatL converts directly there";
  expect_rounded_as_the_host("fixed_to_float_via_double_probe");
}

} // namespace
} // namespace clr::test
