#include "passes/clear_pass.hpp"

namespace clr {

ClearPass::ClearPass(ProgramCache& cache)
    : clear_u32_(cache.kernel("clear.cl", {}, "clear_u32")), clear_u64_(cache.kernel("clear.cl", {}, "clear_u64")) {}

void ClearPass::u32(Launcher& l, const cl::Buffer& buffer, std::size_t count, std::uint32_t value) {
  cl_uint n16 = cl_uint((count + 15) / 16);
  set_args(clear_u32_, buffer, cl_uint(value), n16);
  l.launch("clear", clear_u32_, cl::NDRange(n16), cl::NDRange(64));
}

void ClearPass::u64(Launcher& l, const cl::Buffer& buffer, std::size_t count, std::uint64_t value) {
  cl_uint n16 = cl_uint((count + 15) / 16);
  set_args(clear_u64_, buffer, cl_ulong(value), n16);
  l.launch("clear", clear_u64_, cl::NDRange(n16), cl::NDRange(64));
}

} // namespace clr
