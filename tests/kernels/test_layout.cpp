// The shared records (kernels/clr_shared.h) have one layout on both sides:
// the device compiler's size of every record and offset of every field
// (kernels/probe/layout_probe.cl over probe/layout_fields.h) equal the host
// compiler's. host/cl/shared_layout.cpp pins the host side at compile time.
#include "clr_shared.h"
#include "probe/layout_fields.h"
#include "support/cl_fixture.hpp"

#include <cstddef>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace clr::test {
namespace {

struct Entry {
  std::string what;
  std::uint32_t host;
};

std::vector<Entry> host_layout() {
  std::vector<Entry> e;
#define CLR_HOST_SIZE(T) e.push_back({"sizeof(" #T ")", std::uint32_t(sizeof(T))});
#define CLR_HOST_OFFSET(T, f) e.push_back({"offsetof(" #T ", " #f ")", std::uint32_t(offsetof(T, f))});
  CLR_LAYOUT_FIELDS(CLR_HOST_SIZE, CLR_HOST_OFFSET)
  return e;
}

class Layout : public ClTest {};

TEST_F(Layout, DeviceSizesAndOffsetsEqualTheHosts) {
  std::vector<Entry> host = host_layout();
  DeviceBuffer<std::uint32_t> out("layout");
  out.reserve(ctx(), host.size() + 1);
  cl::Kernel k = cache().kernel("probe/layout_probe.cl", {}, "layout_probe");
  set_args(k, out.buffer());
  Launcher l(queue());
  l.launch("probe", k, cl::NDRange(1), cl::NDRange(1));
  l.collect();
  std::vector<std::uint32_t> device = download(out, host.size() + 1);
  ASSERT_EQ(device.back(), 0xFFFFFFFFu) << "the device wrote another number of entries";
  for (std::size_t i = 0; i < host.size(); ++i)
    EXPECT_EQ(device[i], host[i].host) << host[i].what;
}

} // namespace
} // namespace clr::test
