// The memory budget's arithmetic (render/memory_budget.hpp): --memory-limit
// parsing, the check against each cap and its one-line message, and that the
// budget reads the feature plan's own buffer list. No OpenCL: the renders
// over and under a limit are in tests/faults/test_memory_faults.cpp.
#include "cl/device_buffer.hpp"
#include "cl/error.hpp"
#include "render/capacity_policy.hpp"
#include "render/feature_plan.hpp"
#include "render/memory_budget.hpp"
#include "scene/scene_load.hpp"

#include <algorithm>
#include <gtest/gtest.h>

namespace clr {
namespace {

TEST(ParseMemorySize, WholeNumbersWithBinarySuffixes) {
  EXPECT_EQ(parse_memory_size("1"), 1u);
  EXPECT_EQ(parse_memory_size("4096"), 4096u);
  EXPECT_EQ(parse_memory_size("1K"), 1024u);
  EXPECT_EQ(parse_memory_size("3k"), 3u * 1024);
  EXPECT_EQ(parse_memory_size("512M"), 512ull << 20);
  EXPECT_EQ(parse_memory_size("2G"), 2ull << 30);
  EXPECT_EQ(parse_memory_size("2g"), 2ull << 30);
  EXPECT_EQ(parse_memory_size("1T"), 1ull << 40);
  EXPECT_EQ(parse_memory_size("18446744073709551615"), UINT64_MAX);
  EXPECT_EQ(parse_memory_size("16777215T"), 16777215ull << 40);
}

TEST(ParseMemorySize, RefusesGarbageZeroAndOverflow) {
  for (const char* bad : {"",
                          "G",
                          "abc",
                          "1.5G",
                          "-1",
                          "+1",
                          "1KB",
                          "1KiB",
                          "1 K",
                          " 1",
                          "1 ",
                          "0x10",
                          "1e9",
                          "1P",
                          "12M3",
                          "0",
                          "0K",
                          "000",
                          "18446744073709551616",
                          "99999999999999999999",
                          "16777216T",
                          "17179869184G"}) {
    SCOPED_TRACE(std::string("'") + bad + "'");
    EXPECT_THROW(parse_memory_size(bad), std::invalid_argument);
  }
  try {
    parse_memory_size(std::string(500, '7'));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_LT(std::string(e.what()).size(), 100u) << "a huge value is shortened: " << e.what();
  }
}

TEST(FormatBytes, ReadableUnits) {
  EXPECT_EQ(format_bytes(512), "512 bytes");
  EXPECT_EQ(format_bytes(1536), "1.50 KiB");
  EXPECT_EQ(format_bytes(40ull << 20), "40.0 MiB");
  EXPECT_EQ(format_bytes(3ull << 30), "3.00 GiB");
}

std::vector<PlannedBuffer> sample_buffers() {
  return {{"vis", 800, "keys", "image size x samples"},
          {"shadow_maps", 3000, "depth", "shadow-map resolution"},
          {"image read-back", 200, "image", "image size", true}};
}

TEST(CheckMemoryBudget, FitsAtTheBudgetFailsOneByteBelow) {
  MemoryCaps caps;
  caps.total = {4000, "the memory limit, --memory-limit"};
  EXPECT_NO_THROW(check_memory_budget("render", sample_buffers(), caps));
  caps.total.bytes = 3999;
  try {
    check_memory_budget("render", sample_buffers(), caps);
    FAIL() << "no error";
  } catch (const MemoryError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(e.needed(), 4000u);
    EXPECT_EQ(e.budget(), 3999u);
    for (const char* part : {"render needs 4000 bytes (host + device)", "the budget is 3999 bytes", "--memory-limit",
                             "largest is buffer shadow_maps, 2.93 KiB", "sized by shadow-map resolution"})
      EXPECT_NE(m.find(part), std::string::npos) << part << " in: " << m;
  }
}

TEST(CheckMemoryBudget, DeviceCapsCountDeviceBuffersOnly) {
  MemoryCaps caps;
  caps.device = {3800, "the device's global memory, CL_DEVICE_GLOBAL_MEM_SIZE"};
  EXPECT_NO_THROW(check_memory_budget("render", sample_buffers(), caps)); // 3800 on the device, 200 on the host
  caps.device.bytes = 3799;
  EXPECT_THROW(check_memory_budget("render", sample_buffers(), caps), MemoryError);
  caps = {};
  caps.single_alloc = {3000, "CL_DEVICE_MAX_MEM_ALLOC_SIZE"};
  EXPECT_NO_THROW(check_memory_budget("render", sample_buffers(), caps));
  caps.single_alloc.bytes = 2999;
  try {
    check_memory_budget("render", sample_buffers(), caps);
    FAIL() << "no error";
  } catch (const MemoryError& e) {
    EXPECT_NE(std::string(e.what()).find("shadow_maps"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("CL_DEVICE_MAX_MEM_ALLOC_SIZE"), std::string::npos) << e.what();
  }
}

TEST(MachineMemory, ReportsAvailableMemory) {
  const MemoryCap cap = machine_memory();
  EXPECT_GT(cap.bytes, 1ull << 20);
  EXPECT_LT(cap.bytes, UINT64_MAX) << "MemAvailable was not read";
  EXPECT_FALSE(cap.source.empty());
  EXPECT_EQ(tighter(cap, {1, "one"}).source, "one");
  EXPECT_EQ(tighter({1, "one"}, cap).source, "one");
}

// The budget and `clraster plan` read one list: every buffer the renderer
// sizes from the plan is in it, with a knob, and growth starts from the
// plan's capacities.
TEST(PlanBudget, TheBudgetIsThePlansBufferList) {
  const Scene scene = load_scene_text(R"({"format": "clraster-scene/1", "image": {"width": 64, "height": 32},
      "camera": {"eye": [0, 2, 4], "target": [0, 0, 0]}, "render": {"samples": 4},
      "objects": [{"primitive": "plane", "size": [4, 4]}]})",
                                      ".", "budget.json");
  const FeaturePlan plan = make_feature_plan(scene);
  std::uint64_t device = 0, host = 0;
  for (const PlannedBuffer& b : plan.buffers) {
    EXPECT_FALSE(b.knob.empty()) << b.name;
    (b.host ? host : device) += b.bytes;
  }
  EXPECT_EQ(total_bytes(plan.buffers), device + host);
  EXPECT_GE(host, 64u * 32 * 12) << "the image read back is a host copy";
  const std::uint32_t tris = std::uint32_t(scene.objects[0].mesh->triangles.size());
  const FrameCapacities first = CapacityPolicy(RenderOptions{}.oit_memory_cap, false).first(tris, 0);
  auto setup_tris = std::find_if(plan.buffers.begin(), plan.buffers.end(),
                                 [](const PlannedBuffer& b) { return b.name == "setup_tris"; });
  ASSERT_NE(setup_tris, plan.buffers.end());
  EXPECT_EQ(setup_tris->bytes, DeviceBuffer<clr_RasterTri>::allocation_bytes(first.raster_tris));
  EXPECT_NE(plan.describe().find("memory: " + format_bytes(device + host) + " planned"), std::string::npos)
      << plan.describe();
}

// An allocation the OpenCL runtime refuses (at creation or when a command
// first touches the buffer) is a MemoryError with the code and the call; any
// other failure stays a DeviceError (ClError).
TEST(OpenClFailures, OutOfMemoryCodesBecomeMemoryErrors) {
  for (int code : {CL_MEM_OBJECT_ALLOCATION_FAILURE, CL_OUT_OF_RESOURCES, CL_OUT_OF_HOST_MEMORY}) {
    SCOPED_TRACE(cl_error_name(code));
    try {
      cl_call("clCreateBuffer(vis, 8 bytes)", [&] { throw cl::Error(code, "clCreateBuffer"); });
      FAIL() << "no error";
    } catch (const MemoryError& e) {
      EXPECT_EQ(e.code(), code);
      const std::string m = e.what();
      EXPECT_NE(m.find(cl_error_name(code)), std::string::npos) << m;
      EXPECT_NE(m.find("clCreateBuffer(vis, 8 bytes)"), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
  EXPECT_THROW(cl_call("clSetKernelArg", [] { throw cl::Error(CL_INVALID_VALUE, "x"); }), ClError);
}

} // namespace
} // namespace clr
