// ClearPass (kernels/clear.cl): fills buffers with a value by kernel.
#pragma once

#include "cl/device_buffer.hpp"
#include "cl/launcher.hpp"
#include "cl/program_cache.hpp"

namespace clr {

class ClearPass {
public:
  explicit ClearPass(ProgramCache& cache);
  // Clears the first `count` elements (rounded up to 16; buffers hold >= 16).
  void u32(Launcher& l, const cl::Buffer& buffer, std::size_t count, std::uint32_t value);
  void u64(Launcher& l, const cl::Buffer& buffer, std::size_t count, std::uint64_t value);

private:
  cl::Kernel clear_u32_, clear_u64_;
};

} // namespace clr
