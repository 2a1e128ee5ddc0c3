// Binding of kernel argument structs (cl/kernel_args.hpp): errors name the
// kernel and the argument.
#include "cl/kernel_args.hpp"

namespace clr {
namespace kargs {
namespace {

std::string kernel_name(const cl::Kernel& k) {
  return k.getInfo<CL_KERNEL_FUNCTION_NAME>();
}

} // namespace

void throw_unset(const cl::Kernel& k, const char* name) {
  throw std::logic_error("kernel " + kernel_name(k) + ": argument '" + name + "' not set");
}

void set_raw_arg(cl::Kernel& k, cl_uint index, const char* name, std::size_t size, const void* value) {
  cl_call([&] { return "clSetKernelArg(" + kernel_name(k) + ", " + name + ")"; },
          [&] { k.setArg(index, size, value); });
}

} // namespace kargs

void check_kernel_arg_count(const cl::Kernel& k, cl_uint count) {
  cl_uint actual = k.getInfo<CL_KERNEL_NUM_ARGS>();
  if (actual != count)
    throw std::logic_error("kernel " + kargs::kernel_name(k) + " takes " + std::to_string(actual) +
                           " arguments, its list in kernels/clr_kernel_args.h " + std::to_string(count));
}

} // namespace clr
