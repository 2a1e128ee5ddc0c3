#include "passes/clear_pass.hpp"

#include "render/capacity_policy.hpp"

namespace clr {

ClearPass::ClearPass(ProgramCache& cache) : clear_u32_(cache, "clear.cl", {}), clear_u64_(cache, "clear.cl", {}) {}

void ClearPass::u32(Launcher& l, const cl::Buffer& buffer, std::size_t count, std::uint32_t value) {
  cl_uint n16 = cl_uint(launch::items_for(count, CLR_LANES));
  l.launch("clear", clear_u32_.bind({.dst = buffer, .value = value, .count16 = n16}), cl::NDRange(n16),
           cl::NDRange(launch::kClearGroup));
}

void ClearPass::u64(Launcher& l, const cl::Buffer& buffer, std::size_t count, std::uint64_t value) {
  cl_uint n16 = cl_uint(launch::items_for(count, CLR_LANES));
  l.launch("clear", clear_u64_.bind({.dst = buffer, .value = value, .count16 = n16}), cl::NDRange(n16),
           cl::NDRange(launch::kClearGroup));
}

} // namespace clr
