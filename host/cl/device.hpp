// Picks the OpenCL device and owns its context and in-order profiling queue.
// Default: the first CPU device (PoCL); `--device` or CLRASTER_DEVICE picks
// another by "platform:device" indices or a substring of its name.
#pragma once

#include <CL/opencl.hpp>
#include <string>
#include <vector>

namespace clr {

struct DeviceInfo {
  int platform_index = 0, device_index = 0;
  std::string platform_name, device_name, device_version, driver_version;
  bool is_cpu = false;
  bool has_int64_atomics = false; // cl_khr_int64_extended_atomics (64-bit depth|id keys)
  bool has_fp64 = false;
  std::size_t max_alloc_bytes = 0, global_mem_bytes = 0;
  std::string describe() const; // "0:0 Portable Computing Language / pthread-..."
};

// Every device of every platform; throws std::runtime_error when there is
// none, saying whether no OpenCL platform is installed or an installed
// runtime could not start (and why).
std::vector<DeviceInfo> list_devices();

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
