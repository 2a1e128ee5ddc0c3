// DeviceBuffer<T>: a cl::Buffer with its element count and name; grows (never
// shrinks) on demand, so a frame loop reuses allocations and an overflow retry
// only reallocates what overflowed. Allocation failures name the buffer.
#pragma once

#include "cl/error.hpp"
#include "clr_shared.h"

#include <CL/opencl.hpp>
#include <algorithm>
#include <string>
#include <vector>

namespace clr {

template <class T> class DeviceBuffer {
public:
  explicit DeviceBuffer(std::string name = "buffer") : name_(std::move(name)) {}

  // Elements allocated for a request of `count`: at least CLR_BLOCK, so the
  // buffer can always be bound and cleared in whole vectors.
  static std::size_t allocation(std::size_t count) { return std::max<std::size_t>(count, CLR_BLOCK); }
  static std::size_t allocation_bytes(std::size_t count) { return allocation(count) * sizeof(T); }

  // Ensures room for `count` elements (allocation(count)); returns true when
  // it had to reallocate (old contents are lost).
  bool reserve(cl::Context& ctx, std::size_t count) {
    count = allocation(count);
    if (count <= capacity_ && buffer_())
      return false;
    cl_call("clCreateBuffer(" + name_ + ", " + std::to_string(count * sizeof(T)) + " bytes)",
            [&] { buffer_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, count * sizeof(T)); });
    capacity_ = count;
    return true;
  }

  // Blocking: the caller may free `data` as soon as this returns.
  void upload(cl::Context& ctx, cl::CommandQueue& q, const std::vector<T>& data) {
    reserve(ctx, data.size());
    if (!data.empty())
      cl_call([&] { return "clEnqueueWriteBuffer(" + name_ + ")"; },
              [&] { q.enqueueWriteBuffer(buffer_, CL_TRUE, 0, data.size() * sizeof(T), data.data()); });
  }

  // Not blocking: the caller keeps `data` alive and unchanged until the queue
  // has run the write (a later blocking call on the same in-order queue).
  void upload_async(cl::Context& ctx, cl::CommandQueue& q, const std::vector<T>& data) {
    reserve(ctx, data.size());
    if (!data.empty())
      cl_call([&] { return "clEnqueueWriteBuffer(" + name_ + ")"; },
              [&] { q.enqueueWriteBuffer(buffer_, CL_FALSE, 0, data.size() * sizeof(T), data.data()); });
  }

  std::vector<T> download(cl::CommandQueue& q, std::size_t count) const {
    std::vector<T> out(count);
    if (count)
      cl_call([&] { return "clEnqueueReadBuffer(" + name_ + ")"; },
              [&] { q.enqueueReadBuffer(buffer_, CL_TRUE, 0, count * sizeof(T), out.data()); });
    return out;
  }

  // Elements [first, first + count) as a buffer of their own (a sub-buffer).
  // The byte offset must meet CL_DEVICE_MEM_BASE_ADDR_ALIGN (128 bytes on PoCL);
  // callers lay out per-view data at 128-byte strides.
  cl::Buffer sub(std::size_t first, std::size_t count) const {
    cl_buffer_region region{first * sizeof(T), std::max<std::size_t>(count, 1) * sizeof(T)};
    return cl_call("clCreateSubBuffer(" + name_ + ")", [&] {
      return const_cast<cl::Buffer&>(buffer_).createSubBuffer(CL_MEM_READ_WRITE, CL_BUFFER_CREATE_TYPE_REGION, &region);
    });
  }

  const cl::Buffer& buffer() const { return buffer_; }
  std::size_t capacity() const { return capacity_; }
  std::size_t bytes() const { return capacity_ * sizeof(T); }
  const std::string& name() const { return name_; }

private:
  std::string name_;
  cl::Buffer buffer_;
  std::size_t capacity_ = 0;
};

} // namespace clr
