// Named kernel launches on the in-order queue. Every launch carries its stage
// name (for errors and timing); its profiling event is kept until collect(),
// which waits once for the whole frame and sums device time per stage.
#pragma once

#include "cl/error.hpp"
#include "clraster/clraster.hpp" // StageTime, WorkGroupSizes

#include <CL/opencl.hpp>
#include <string>
#include <utility>
#include <vector>

namespace clr {

class Launcher {
public:
  explicit Launcher(cl::CommandQueue& queue, WorkGroupSizes sizes = WorkGroupSizes::standard)
      : queue_(queue), sizes_(sizes) {}

  // `global` is rounded up to a multiple of `local` (PoCL rejects non-uniform
  // work-groups); kernels bound-check their ids. `local` is resized by the
  // WorkGroupSizes policy.
  void launch(const std::string& stage, cl::Kernel& kernel, cl::NDRange global, cl::NDRange local);
  // For kernels that read get_group_id/get_local_id: `local` is kept as given.
  void launch_fixed_group(const std::string& stage, cl::Kernel& kernel, cl::NDRange global, cl::NDRange local);
  // Waits for the queue, then returns per-stage device times in first-launch order.
  std::vector<StageTime> collect();
  cl::CommandQueue& queue() { return queue_; }

  // While a Scope lives, every launch is timed under its stage name (e.g. all
  // the passes of one light's shadow map under "shadow map: light 1").
  class Scope {
  public:
    Scope(Launcher& l, std::string stage) : l_(l), saved_(std::move(l.scope_)) { l_.scope_ = std::move(stage); }
    ~Scope() { l_.scope_ = std::move(saved_); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

  private:
    Launcher& l_;
    std::string saved_;
  };

private:
  void enqueue(const std::string& stage, cl::Kernel& kernel, const cl::NDRange& global, const cl::NDRange& local);

  std::string scope_;
  cl::CommandQueue& queue_;
  WorkGroupSizes sizes_;
  struct Timed {
    std::string scope, stage; // scope empty when none was open
    cl::Event event;
  };
  std::vector<Timed> events_;
};

// Sets kernel arguments first..first+n-1 in order, naming the kernel in errors.
template <class... Args> void set_args_from(cl::Kernel& kernel, cl_uint first, const Args&... args) {
  cl_uint index = first;
  auto call = [&] {
    return "clSetKernelArg(" + kernel.getInfo<CL_KERNEL_FUNCTION_NAME>() + ", " + std::to_string(index) + ")";
  };
  (cl_call(call,
           [&] {
             kernel.setArg(index, args);
             ++index;
           }),
   ...);
}

// Sets kernel arguments 0..n-1 in order.
template <class... Args> void set_args(cl::Kernel& kernel, const Args&... args) {
  set_args_from(kernel, 0, args...);
}

} // namespace clr
