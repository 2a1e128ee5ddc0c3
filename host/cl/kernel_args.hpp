// The host side of kernels/clr_kernel_args.h: for every kernel K a struct
// kargs::K with one member per argument of its list, named as in the kernel
// (BUF: a BufferArg, VAL: a ValueArg of the list's type, GROUP: the group's
// struct), and StageKernel<kargs::K>, the kernel created by that name and
// bound from such a struct in the list's order. Passes fill the struct by
// member name (designated initializers), so no host code counts positions.
#pragma once

#include "cl/device_buffer.hpp"
#include "cl/error.hpp"
#include "cl/program_cache.hpp"
#include "clr_shared.h"

#include <CL/opencl.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace clr::kargs {

// A buffer argument: held by handle (no reference counting per launch), so it
// takes only buffers that outlive the bind (never a temporary).
class BufferArg {
public:
  BufferArg() = default;
  BufferArg(const cl::Buffer& b) : mem_(b()), set_(true) {} // NOLINT: implicit by design
  template <class T> BufferArg(const DeviceBuffer<T>& b) : BufferArg(b.buffer()) {}
  BufferArg(const cl::Buffer&&) = delete;
  void bind(cl::Kernel& k, cl_uint index, const char* name) const;

private:
  cl_mem mem_ = nullptr; // may be null: an argument the variant never reads
  bool set_ = false;
};

template <class T> class ValueArg {
public:
  ValueArg() = default;
  ValueArg(const T& v) : value_(v), set_(true) {} // NOLINT: implicit by design
  void bind(cl::Kernel& k, cl_uint index, const char* name) const;

private:
  T value_{};
  bool set_ = false;
};

[[noreturn]] void throw_unset(const cl::Kernel& k, const char* name);
void set_raw_arg(cl::Kernel& k, cl_uint index, const char* name, std::size_t size, const void* value);

inline void BufferArg::bind(cl::Kernel& k, cl_uint index, const char* name) const {
  if (!set_)
    throw_unset(k, name);
  set_raw_arg(k, index, name, sizeof(cl_mem), &mem_);
}

template <class T> void ValueArg<T>::bind(cl::Kernel& k, cl_uint index, const char* name) const {
  if (!set_)
    throw_unset(k, name);
  set_raw_arg(k, index, name, sizeof(T), &value_);
}

} // namespace clr::kargs

#define CLR_KARG_MEMBER_BUF_(T, N) ::clr::kargs::BufferArg N;
#define CLR_KARG_MEMBER_VAL_(T, N) ::clr::kargs::ValueArg<T> N;
#define CLR_KARG_MEMBER_GROUP_(L, N) ::clr::kargs::L N;
#define CLR_KARG_COUNT_(T, N) +1
#define CLR_KARG_COUNT_GROUP_(L, N) +::clr::kargs::L::count
#define CLR_KARG_BIND_(T, N) N.bind(k, index++, #N);
#define CLR_KARG_BIND_GROUP_(L, N) N.bind(k, index);
// struct K: its kernel's name, the argument count, the members, and bind()
// from argument `index` on.
#define CLR_KARG_STRUCT_(K)                                                                                            \
  struct K {                                                                                                           \
    static constexpr const char* kernel_name = #K;                                                                     \
    static constexpr cl_uint count = 0 CLR_ARGS_##K(CLR_KARG_COUNT_, CLR_KARG_COUNT_, CLR_KARG_COUNT_GROUP_);          \
    CLR_ARGS_##K(CLR_KARG_MEMBER_BUF_, CLR_KARG_MEMBER_VAL_, CLR_KARG_MEMBER_GROUP_);                                  \
    void bind(cl::Kernel& k, cl_uint& index) const {                                                                   \
      CLR_ARGS_##K(CLR_KARG_BIND_, CLR_KARG_BIND_, CLR_KARG_BIND_GROUP_)                                               \
    }                                                                                                                  \
  };

namespace clr::kargs {

// Groups first: the kernels' structs hold them as members.
CLR_KARG_STRUCT_(view_lighting)
CLR_KARG_STRUCT_(shade_inputs)
CLR_KARG_STRUCT_(transparent_tiles)
CLR_KARG_STRUCT_(output_image)
CLR_KARG_STRUCT_(generated_geometry)
CLR_KARG_STRUCT_(caster_geometry)
CLR_KARG_STRUCT_(alpha_mask_inputs)

CLR_KARG_STRUCT_(vertex_transform)
CLR_KARG_STRUCT_(vertex_light)
CLR_KARG_STRUCT_(face_light)
CLR_KARG_STRUCT_(setup_triangles)
CLR_KARG_STRUCT_(bin_count)
CLR_KARG_STRUCT_(bin_offsets)
CLR_KARG_STRUCT_(bin_scatter)
CLR_KARG_STRUCT_(bin_count_wide)
CLR_KARG_STRUCT_(bin_scatter_wide)
CLR_KARG_STRUCT_(raster_tiles)
CLR_KARG_STRUCT_(shade_samples)
CLR_KARG_STRUCT_(oit_insert)
CLR_KARG_STRUCT_(resolve_sort_blend)
CLR_KARG_STRUCT_(tile_sort)
CLR_KARG_STRUCT_(sorted_blend)
CLR_KARG_STRUCT_(weighted_accumulate)
CLR_KARG_STRUCT_(weighted_composite)
CLR_KARG_STRUCT_(output_rgb8)
CLR_KARG_STRUCT_(output_float)
CLR_KARG_STRUCT_(output_rgb8_row)
CLR_KARG_STRUCT_(output_float_row)
CLR_KARG_STRUCT_(clear_u32)
CLR_KARG_STRUCT_(clear_u64)
CLR_KARG_STRUCT_(planar_project)
CLR_KARG_STRUCT_(volume_extrude)

} // namespace clr::kargs

namespace clr {

// Checks that kernel `k` takes `count` arguments (its list's); throws
// std::logic_error naming the kernel otherwise.
void check_kernel_arg_count(const cl::Kernel& k, cl_uint count);

// A kernel bound only through its argument struct: created by the struct's
// kernel name from `file`, checked against the list's argument count.
template <class Args> class StageKernel {
public:
  StageKernel() = default;
  StageKernel(ProgramCache& cache, const std::string& file, const std::vector<std::string>& defines)
      : kernel_(cache.kernel(file, defines, Args::kernel_name)), lanes_(cache.lanes()) {
    check_kernel_arg_count(kernel_, Args::count);
  }
  // Sets every argument; returns the kernel for the launch.
  cl::Kernel& bind(const Args& args) {
    cl_uint index = 0;
    args.bind(kernel_, index);
    return kernel_;
  }
  explicit operator bool() const { return kernel_() != nullptr; }
  // The vector lanes the kernel was built for (ProgramCache::lanes): samples,
  // vertices or triangles per work-item of the per-lane kernels.
  std::uint32_t lanes() const { return lanes_; }

private:
  cl::Kernel kernel_;
  std::uint32_t lanes_ = 16;
};

} // namespace clr
