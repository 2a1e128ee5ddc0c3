// Template part of cl/error.hpp (kept apart so error.hpp reads as an interface).
#pragma once

#include <CL/opencl.hpp>

namespace clr {

template <class F> decltype(auto) cl_call(const std::string& call, F&& f) {
  try {
    return f();
  } catch (const cl::BuildError& e) {
    std::string log;
    for (const auto& [device, text] : e.getBuildLog())
      log += text;
    throw ClError(e.err(), call, log);
  } catch (const cl::Error& e) {
    throw ClError(e.err(), call + " (" + e.what() + ")");
  }
}

} // namespace clr
