// Template part of cl/error.hpp (kept apart so error.hpp reads as an interface).
#pragma once

#include <CL/opencl.hpp>
#include <string>
#include <type_traits>

namespace clr {

template <class Call> std::string describe_call(const Call& call) {
  if constexpr (std::is_invocable_v<const Call&>)
    return call();
  else
    return std::string(call);
}

template <class Call, class F> decltype(auto) cl_call(const Call& call, F&& f) {
  try {
    return f();
  } catch (const cl::BuildError& e) {
    std::string log;
    for (const auto& [device, text] : e.getBuildLog())
      log += text;
    throw ClError(e.err(), describe_call(call), log);
  } catch (const cl::Error& e) {
    throw_cl_error(e.err(), describe_call(call) + " (" + e.what() + ")");
  }
}

} // namespace clr
