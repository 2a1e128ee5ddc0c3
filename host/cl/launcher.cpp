// Launch rounding, error naming and per-stage profiling sums.
#include "cl/launcher.hpp"

#include <algorithm>

namespace clr {
namespace {

cl::NDRange round_up(const cl::NDRange& global, const cl::NDRange& local) {
  std::size_t g[3] = {1, 1, 1};
  for (cl_uint i = 0; i < global.dimensions(); ++i) {
    std::size_t l = local.dimensions() > i ? local.get()[i] : 1;
    g[i] = (global.get()[i] + l - 1) / l * l;
  }
  if (global.dimensions() == 1)
    return cl::NDRange(g[0]);
  if (global.dimensions() == 2)
    return cl::NDRange(g[0], g[1]);
  return cl::NDRange(g[0], g[1], g[2]);
}

cl::NDRange resized(const cl::NDRange& local, WorkGroupSizes sizes) {
  if (sizes == WorkGroupSizes::standard)
    return local;
  std::size_t l[3] = {1, 1, 1};
  if (sizes == WorkGroupSizes::quadrupled)
    for (cl_uint i = 0; i < local.dimensions(); ++i)
      l[i] = local.get()[i] * (i == 0 ? 4 : 1);
  if (local.dimensions() == 1)
    return cl::NDRange(l[0]);
  if (local.dimensions() == 2)
    return cl::NDRange(l[0], l[1]);
  return cl::NDRange(l[0], l[1], l[2]);
}

} // namespace

void Launcher::launch(const std::string& stage, cl::Kernel& kernel, cl::NDRange global, cl::NDRange local) {
  enqueue(stage, kernel, global, resized(local, sizes_));
}

void Launcher::launch_fixed_group(const std::string& stage, cl::Kernel& kernel, cl::NDRange global, cl::NDRange local) {
  enqueue(stage, kernel, global, local);
}

void Launcher::enqueue(const std::string& stage, cl::Kernel& kernel, const cl::NDRange& global,
                       const cl::NDRange& local) {
  for (cl_uint i = 0; i < global.dimensions(); ++i)
    if (global.get()[i] == 0)
      return; // nothing to do (an empty view or list)
  cl::Event event;
  auto call = [&] {
    return "clEnqueueNDRangeKernel(" + stage + ": " + kernel.getInfo<CL_KERNEL_FUNCTION_NAME>() + ")";
  };
  cl_call(call,
          [&] { queue_.enqueueNDRangeKernel(kernel, cl::NullRange, round_up(global, local), local, nullptr, &event); });
  events_.push_back({scope_, stage, event});
}

namespace {

StageTime& entry(std::vector<StageTime>& list, const std::string& stage) {
  auto it = std::find_if(list.begin(), list.end(), [&](const StageTime& s) { return s.stage == stage; });
  if (it == list.end())
    it = list.insert(list.end(), StageTime{stage, 0, 0, {}});
  return *it;
}

} // namespace

std::vector<StageTime> Launcher::collect() {
  cl_call("clFinish", [&] { queue_.finish(); });
  std::vector<StageTime> out;
  for (auto& [scope, stage, event] : events_) {
    cl_ulong start = event.getProfilingInfo<CL_PROFILING_COMMAND_START>();
    cl_ulong end = event.getProfilingInfo<CL_PROFILING_COMMAND_END>();
    double ms = double(end - start) * 1e-6;
    StageTime& top = entry(out, scope.empty() ? stage : scope);
    top.ms += ms;
    ++top.launches;
    if (!scope.empty()) {
      StageTime& part = entry(top.parts, stage);
      part.ms += ms;
      ++part.launches;
    }
  }
  events_.clear();
  return out;
}

} // namespace clr
