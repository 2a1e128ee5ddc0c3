// ClearPass (kernels/clear.cl): fills buffers with a value by kernel.
#pragma once

#include "cl/device_buffer.hpp"
#include "passes/pass.hpp"

namespace clr {

class ClearPass {
public:
  explicit ClearPass(ProgramCache& cache);
  // Clears the first `count` elements (rounded up to whole vectors; buffers hold
  // at least that many, cl/device_buffer.hpp).
  void u32(Launcher& l, const cl::Buffer& buffer, std::size_t count, std::uint32_t value);
  void u64(Launcher& l, const cl::Buffer& buffer, std::size_t count, std::uint64_t value);

private:
  StageKernel<kargs::clear_u32> clear_u32_;
  StageKernel<kargs::clear_u64> clear_u64_;
};

} // namespace clr
