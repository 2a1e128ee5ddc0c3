// Kernel arguments by name (kernels/clr_kernel_args.h, host/cl/kernel_args.hpp):
// every kernel the renderer binds takes exactly its list's arguments, a
// struct binds them in the list's order whatever order the host names them
// in, an argument left unset is refused by name, and a kernel whose count is
// not its list's is refused when created.
#include "cl/kernel_args.hpp"
#include "support/cl_fixture.hpp"

#include <gtest/gtest.h>

namespace clr::test {
namespace {

class KernelArgs : public ClTest {};

template <class Args> void expect_matches(ProgramCache& cache, const char* file, std::vector<std::string> defines) {
  SCOPED_TRACE(std::string(file) + " " + Args::kernel_name);
  EXPECT_NO_THROW((StageKernel<Args>(cache, file, defines)));
}

TEST_F(KernelArgs, EveryKernelTakesItsListsArguments) {
  const std::vector<std::string> shading = {"CLR_HAS_POINT", "CLR_HAS_PHONG", "CLR_HAS_GOURAUD", "CLR_HAS_FLAT"};
  std::vector<std::string> transparent = shading;
  transparent.push_back("CLR_HAS_TRANSPARENCY");
  expect_matches<kargs::vertex_transform>(cache(), "vertex.cl", {});
  expect_matches<kargs::vertex_transform>(cache(), "vertex.cl", {"CLR_DEPTH_ONLY"});
  expect_matches<kargs::vertex_light>(cache(), "vertex.cl", shading);
  expect_matches<kargs::face_light>(cache(), "vertex.cl", shading);
  expect_matches<kargs::setup_triangles>(cache(), "setup.cl", {});
  expect_matches<kargs::bin_count>(cache(), "bin.cl", {});
  expect_matches<kargs::bin_offsets>(cache(), "bin.cl", {});
  expect_matches<kargs::bin_scatter>(cache(), "bin.cl", {});
  expect_matches<kargs::bin_count_wide>(cache(), "bin.cl", {});
  expect_matches<kargs::bin_scatter_wide>(cache(), "bin.cl", {});
  for (const char* mode : {"", "CLR_DEPTH_ONLY", "CLR_RASTER_MASK", "CLR_RASTER_STENCIL", "CLR_RASTER_COUNT"})
    expect_matches<kargs::raster_tiles>(cache(), "raster.cl",
                                        *mode ? std::vector<std::string>{mode} : std::vector<std::string>{});
  expect_matches<kargs::shade_samples>(cache(), "shade.cl", shading);
  expect_matches<kargs::output_rgb8>(cache(), "output.cl", {});
  expect_matches<kargs::output_float>(cache(), "output.cl", {});
  expect_matches<kargs::output_rgb8_row>(cache(), "output.cl", {});
  expect_matches<kargs::output_float_row>(cache(), "output.cl", {});
  expect_matches<kargs::clear_u32>(cache(), "clear.cl", {});
  expect_matches<kargs::clear_u64>(cache(), "clear.cl", {});
#if CLR_WITH_SHADOWS
  expect_matches<kargs::planar_project>(cache(), "shadow_planar.cl", {});
  expect_matches<kargs::volume_extrude>(cache(), "shadow_volume.cl", {});
#endif
#if CLR_WITH_TRANSPARENCY
  expect_matches<kargs::oit_insert>(cache(), "oit_insert.cl", transparent);
  expect_matches<kargs::resolve_sort_blend>(cache(), "resolve.cl", {});
  expect_matches<kargs::tile_sort>(cache(), "oit_sorted.cl", transparent);
  expect_matches<kargs::sorted_blend>(cache(), "oit_sorted.cl", transparent);
  expect_matches<kargs::weighted_accumulate>(cache(), "oit_weighted.cl", transparent);
  expect_matches<kargs::weighted_composite>(cache(), "oit_weighted.cl", transparent);
#endif
}

TEST_F(KernelArgs, AKernelWhoseCountIsNotItsListsIsRefused) {
  cl::Kernel k = cache().kernel("clear.cl", {}, "clear_u32");
  EXPECT_NO_THROW(check_kernel_arg_count(k, kargs::clear_u32::count));
  try {
    check_kernel_arg_count(k, kargs::clear_u32::count + 1);
    ADD_FAILURE() << "no error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("clear_u32"), std::string::npos) << e.what();
  }
}

TEST_F(KernelArgs, AnUnsetArgumentIsRefusedByName) {
  StageKernel<kargs::clear_u32> clear(cache(), "clear.cl", {});
  DeviceBuffer<std::uint32_t> dst("dst");
  dst.reserve(ctx(), 16);
  kargs::clear_u32 args;
  args.dst = dst;
  args.value = 1u; // items left out (with designated initializers GCC warns too)
  try {
    clear.bind(args);
    ADD_FAILURE() << "no error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("'items'"), std::string::npos) << e.what();
  }
}

// clear_u32(dst, value, items): two uint arguments side by side, so a
// binding that swapped them would fill another count with another value.
TEST_F(KernelArgs, MembersReachTheKernelInTheListsOrder) {
  StageKernel<kargs::clear_u32> clear(cache(), "clear.cl", {});
  DeviceBuffer<std::uint32_t> dst("dst");
  upload(dst, std::vector<std::uint32_t>(4 * CLR_BLOCK, 7u));
  kargs::clear_u32 args;
  args.items = 2u; // assigned out of the list's order on purpose
  args.value = 5u;
  args.dst = dst;
  Launcher l(queue());
  l.launch("clear", clear.bind(args), cl::NDRange(2), cl::NDRange(1));
  l.collect();
  std::vector<std::uint32_t> out = download(dst, 4 * CLR_BLOCK);
  for (std::size_t i = 0; i < out.size(); ++i)
    ASSERT_EQ(out[i], i < 2 * CLR_BLOCK ? 5u : 7u) << "element " << i;
}

} // namespace
} // namespace clr::test
