// Device enumeration and selection; the queue is in order with profiling on,
// so every launch can be timed from its event.
#include "cl/device.hpp"

#include "cl/error.hpp"

#include <cstdlib>
#include <stdexcept>

namespace clr {
namespace {

DeviceInfo describe_device(const cl::Platform& p, const cl::Device& d, int pi, int di) {
  DeviceInfo info;
  info.platform_index = pi;
  info.device_index = di;
  info.platform_name = p.getInfo<CL_PLATFORM_NAME>();
  info.device_name = d.getInfo<CL_DEVICE_NAME>();
  info.device_version = d.getInfo<CL_DEVICE_VERSION>();
  info.driver_version = d.getInfo<CL_DRIVER_VERSION>();
  info.is_cpu = (d.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_CPU) != 0;
  std::string ext = d.getInfo<CL_DEVICE_EXTENSIONS>();
  info.has_int64_atomics = ext.find("cl_khr_int64_extended_atomics") != std::string::npos;
  info.has_fp64 = ext.find("cl_khr_fp64") != std::string::npos;
  info.max_alloc_bytes = d.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
  info.global_mem_bytes = d.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
  return info;
}

struct Candidate {
  DeviceInfo info;
  cl::Device device;
};

// PoCL's CPU device: pin its worker threads to CPUs (POCL_AFFINITY) unless
// the environment already says. On the 2-vCPU host a frame loop's median
// came out bimodal unpinned (gouraud-flat, 10 frames a run: 4.2-7.1 ms, two
// workers on one vCPU) and 3.9-4.8 ms pinned (docs/performance.md). PoCL
// reads it once, when the first OpenCL call loads the platform.
void prefer_pinned_pocl_workers() {
  setenv("POCL_AFFINITY", "1", /*overwrite=*/0);
}

std::vector<Candidate> all_devices() {
  prefer_pinned_pocl_workers();
  std::vector<cl::Platform> platforms;
  try {
    cl::Platform::get(&platforms);
  } catch (const cl::Error&) {
    return {}; // no ICD or no platform: reported by the caller
  }
  std::vector<Candidate> out;
  for (std::size_t pi = 0; pi < platforms.size(); ++pi) {
    std::vector<cl::Device> devices;
    try {
      platforms[pi].getDevices(CL_DEVICE_TYPE_ALL, &devices);
    } catch (const cl::Error&) {
      continue; // a platform without devices
    }
    for (std::size_t di = 0; di < devices.size(); ++di)
      out.push_back({describe_device(platforms[pi], devices[di], int(pi), int(di)), devices[di]});
  }
  return out;
}

bool matches(const DeviceInfo& info, const std::string& spec) {
  if (spec == std::to_string(info.platform_index) + ":" + std::to_string(info.device_index))
    return true;
  return info.device_name.find(spec) != std::string::npos || info.platform_name.find(spec) != std::string::npos;
}

Candidate pick(const std::string& spec) {
  std::vector<Candidate> all = all_devices();
  if (all.empty())
    throw std::runtime_error("no OpenCL device found (is pocl-opencl-icd installed?)");
  for (const Candidate& c : all)
    if (spec.empty() ? c.info.is_cpu : matches(c.info, spec))
      return c;
  if (spec.empty())
    return all.front();
  throw std::runtime_error("no OpenCL device matches '" + spec + "' (see `clraster devices`)");
}

} // namespace

std::string DeviceInfo::describe() const {
  return std::to_string(platform_index) + ":" + std::to_string(device_index) + " " + platform_name + " / " +
         device_name + " (" + device_version + ", driver " + driver_version + ")";
}

std::vector<DeviceInfo> list_devices() {
  std::vector<DeviceInfo> out;
  for (const Candidate& c : all_devices())
    out.push_back(c.info);
  return out;
}

ClDevice::ClDevice(const std::string& spec) {
  std::string chosen = spec;
  if (chosen.empty())
    if (const char* env = std::getenv("CLRASTER_DEVICE"))
      chosen = env;
  Candidate c = pick(chosen);
  info_ = c.info;
  device_ = c.device;
  if (!info_.has_int64_atomics)
    throw std::runtime_error("device " + info_.describe() +
                             " lacks cl_khr_int64_extended_atomics, which the 64-bit depth|id "
                             "visibility keys need");
  cl_call("clCreateContext", [&] { context_ = cl::Context(device_); });
  cl_call("clCreateCommandQueue", [&] { queue_ = cl::CommandQueue(context_, device_, CL_QUEUE_PROFILING_ENABLE); });
}

} // namespace clr
