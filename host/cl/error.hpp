// clr::ClError: every OpenCL failure as one exception (a public clr::DeviceError)
// carrying the error code, its CL_* name, the call (with the launch or buffer
// name) and, for program builds, the build log. Thrown only from the cl/ layer and the passes.
#pragma once

#include "clraster/errors.hpp"

#include <string>

namespace clr {

const char* cl_error_name(int code);

class ClError : public DeviceError {
public:
  ClError(int code, std::string call, std::string build_log = {});
  const std::string& call() const { return call_; }
  const std::string& build_log() const { return build_log_; }

private:
  std::string call_;
  std::string build_log_;
};

// Throws the ClError for `code` in `call`, or for the codes that mean memory
// ran out (CL_MEM_OBJECT_ALLOCATION_FAILURE, CL_OUT_OF_RESOURCES,
// CL_OUT_OF_HOST_MEMORY) a clr::MemoryError carrying the code.
[[noreturn]] void throw_cl_error(int code, const std::string& call);

// Runs `f`, turning a cl::Error thrown inside into a ClError (or MemoryError) naming `call`:
// a string, or a callable returning one, called only on failure (the frame
// loop's launches and argument settings would otherwise build a string each:
// several microseconds of host time a launch, taken from the device's
// worker threads on a 2-core machine).
template <class Call, class F> decltype(auto) cl_call(const Call& call, F&& f);

} // namespace clr

#include "cl/error_impl.hpp"
