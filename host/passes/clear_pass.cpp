#include "passes/clear_pass.hpp"

#include "render/capacity_policy.hpp"

namespace clr {

ClearPass::ClearPass(ProgramCache& cache) : clear_u32_(cache, "clear.cl", {}), clear_u64_(cache, "clear.cl", {}) {}

void ClearPass::u32(Launcher& l, const cl::Buffer& buffer, std::size_t count, std::uint32_t value) {
  cl_uint items = cl_uint(launch::items_for(count, clear_u32_.lanes()));
  l.launch("clear", clear_u32_.bind({.dst = buffer, .value = value, .items = items}), cl::NDRange(items),
           cl::NDRange(launch::kClearGroup));
}

void ClearPass::u64(Launcher& l, const cl::Buffer& buffer, std::size_t count, std::uint64_t value) {
  cl_uint items = cl_uint(launch::items_for(count, clear_u64_.lanes()));
  l.launch("clear", clear_u64_.bind({.dst = buffer, .value = value, .items = items}), cl::NDRange(items),
           cl::NDRange(launch::kClearGroup));
}

} // namespace clr
