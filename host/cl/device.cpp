// Device enumeration and selection; the queue is in order with profiling on,
// so every launch can be timed from its event.
#include "cl/device.hpp"

#include "cl/error.hpp"
#include "cl/program_cache.hpp"
#include "image/message_text.hpp"

#include <cstdio>
#include <cstdlib>
#include <dlfcn.h>
#include <fstream>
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
  info.has_int64_atomics = ext.find("cl_khr_int64_base_atomics") != std::string::npos &&
                           ext.find("cl_khr_int64_extended_atomics") != std::string::npos;
  info.has_fp64 = ext.find("cl_khr_fp64") != std::string::npos;
  info.max_alloc_bytes = d.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
  info.global_mem_bytes = d.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
  return info;
}

// CL_DEVICE_VERSION is "OpenCL <major>.<minor> <vendor text>".
bool opencl_at_least_2_0(const std::string& device_version) {
  int major = 0, minor = 0;
  if (std::sscanf(device_version.c_str(), "OpenCL %d.%d", &major, &minor) != 2)
    return false;
  return major >= 2;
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

// The runtimes the ICD loader is told about: the libraries named by the
// .icd files of OCL_ICD_VENDORS (a directory or one file) or /etc/OpenCL/vendors.
std::vector<std::pair<std::filesystem::path, std::string>> installed_icds() {
  namespace fs = std::filesystem;
  const char* env = std::getenv("OCL_ICD_VENDORS");
  const fs::path where = env ? fs::path(env) : fs::path("/etc/OpenCL/vendors");
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_directory(where, ec)) {
    for (fs::directory_iterator it(where, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".icd")
        files.push_back(it->path());
  } else if (fs::is_regular_file(where, ec)) {
    files.push_back(where);
  }
  std::vector<std::pair<fs::path, std::string>> out;
  for (const fs::path& f : files) {
    std::ifstream in(f);
    std::string library;
    if (std::getline(in, library) && !library.empty())
      out.emplace_back(f, library);
  }
  return out;
}

// Why no OpenCL platform came up, as a user can act on it: none installed,
// or installed runtimes that could not start (with the loader's reason).
std::string no_platform_reason(int code) {
  const auto icds = installed_icds();
  if (icds.empty())
    return "no OpenCL platform installed (the ICD loader found no runtime in /etc/OpenCL/vendors; "
           "install pocl-opencl-icd: bash scripts/install-deps.sh)";
  std::string reasons;
  for (const auto& [file, library] : icds) {
    void* handle = ::dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
    const char* error = handle ? nullptr : ::dlerror();
    reasons += (reasons.empty() ? "" : "; ") + file.filename().string() + ": " +
               (handle ? library + " loads but reports no platform" : std::string(error ? error : "cannot load"));
    if (handle)
      ::dlclose(handle);
  }
  return "the OpenCL runtime could not start (" + std::string(cl_error_name(code)) + ", " + std::to_string(code) +
         "): " + shorten_for_message(reasons, kMaxMessageChars / 2);
}

struct Enumeration {
  std::vector<Candidate> devices;
  std::string problem; // why there are none
};

Enumeration enumerate_devices() {
  prefer_pinned_pocl_workers();
  configure_runtime_cache(ProgramCache::default_disk_dir()); // before the platform loads
  std::vector<cl::Platform> platforms;
  try {
    cl::Platform::get(&platforms);
  } catch (const cl::Error& e) {
    return {{}, no_platform_reason(e.err())};
  }
  if (platforms.empty())
    return {{}, no_platform_reason(-1001)};
  Enumeration result;
  for (std::size_t pi = 0; pi < platforms.size(); ++pi) {
    std::vector<cl::Device> devices;
    try {
      platforms[pi].getDevices(CL_DEVICE_TYPE_ALL, &devices);
    } catch (const cl::Error& e) {
      std::string name = "platform " + std::to_string(pi);
      try {
        name = platforms[pi].getInfo<CL_PLATFORM_NAME>();
      } catch (const cl::Error&) {
      }
      result.problem +=
          (result.problem.empty() ? "" : "; ") + name + " has no usable device (" + cl_error_name(e.err()) + ")";
      continue;
    }
    for (std::size_t di = 0; di < devices.size(); ++di)
      result.devices.push_back({describe_device(platforms[pi], devices[di], int(pi), int(di)), devices[di]});
  }
  return result;
}

bool matches(const DeviceInfo& info, const std::string& spec) {
  if (spec == std::to_string(info.platform_index) + ":" + std::to_string(info.device_index))
    return true;
  return info.device_name.find(spec) != std::string::npos || info.platform_name.find(spec) != std::string::npos;
}

Candidate pick(const std::string& spec) {
  Enumeration found = enumerate_devices();
  const std::vector<Candidate>& all = found.devices;
  if (all.empty())
    throw DeviceError("no OpenCL device: " + found.problem);
  for (const Candidate& c : all)
    if (spec.empty() ? c.info.is_cpu : matches(c.info, spec))
      return c;
  if (spec.empty())
    return all.front();
  throw DeviceError("no OpenCL device matches '" + shorten_for_message(spec) + "' (see `clraster devices`)");
}

} // namespace

std::string DeviceInfo::describe() const {
  return std::to_string(platform_index) + ":" + std::to_string(device_index) + " " + platform_name + " / " +
         device_name + " (" + device_version + ", driver " + driver_version + ")";
}

std::vector<DeviceInfo> list_devices() {
  Enumeration found = enumerate_devices();
  if (found.devices.empty())
    throw DeviceError("no OpenCL device: " + found.problem);
  std::vector<DeviceInfo> out;
  for (const Candidate& c : found.devices)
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
  // What the host and kernels need (README, "Devices"): OpenCL 2.0 entry
  // points (CL_HPP_MINIMUM_OPENCL_VERSION=200) and 64-bit atomics;
  // cl_khr_fp64 is optional (lib/precise.clh falls back to float).
  if (!opencl_at_least_2_0(info_.device_version))
    throw DeviceError("device " + info_.describe() + " is older than OpenCL 2.0, which clraster's host needs");
  if (!info_.has_int64_atomics)
    throw DeviceError("device " + info_.describe() +
                      " lacks cl_khr_int64_base_atomics or cl_khr_int64_extended_atomics, which the 64-bit "
                      "depth|id visibility keys need");
  cl_call("clCreateContext", [&] { context_ = cl::Context(device_); });
  cl_call("clCreateCommandQueue", [&] { queue_ = cl::CommandQueue(context_, device_, CL_QUEUE_PROFILING_ENABLE); });
}

} // namespace clr
