// Picks the OpenCL device and owns its context and in-order profiling queue.
// Default: the first CPU device (PoCL); `--device` or CLRASTER_DEVICE picks
// another by "platform:device" indices or a substring of its name.
#pragma once

#include "clraster/stats.hpp"

#include <CL/opencl.hpp>
#include <string>
#include <vector>

namespace clr {

class ClDevice {
public:
  // `spec` empty: CLRASTER_DEVICE if set, else the first CPU device.
  explicit ClDevice(const std::string& spec = "");
  const DeviceInfo& info() const { return info_; }
  cl::Context& context() { return context_; }
  cl::Device& device() { return device_; }
  cl::CommandQueue& queue() { return queue_; }

private:
  DeviceInfo info_;
  cl::Device device_;
  cl::Context context_;
  cl::CommandQueue queue_;
};

} // namespace clr
