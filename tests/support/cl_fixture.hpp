// One OpenCL device, queue and program cache per test binary, plus helpers to
// run single stages on hand-built inputs (the kernel-level tests of tests/kernels).
#pragma once

#include "cl/device.hpp"
#include "cl/launcher.hpp"
#include "cl/program_cache.hpp"
#include "render/frame_buffers.hpp"

#include <gtest/gtest.h>
#include <memory>

namespace clr::test {

struct ClEnv {
  ClDevice device;
  ProgramCache cache;
  ClEnv();
};

// The shared environment (created on first use, lives until the binary exits).
ClEnv& cl_env();

class ClTest : public ::testing::Test {
protected:
  cl::Context& ctx() { return cl_env().device.context(); }
  cl::CommandQueue& queue() { return cl_env().device.queue(); }
  ProgramCache& cache() { return cl_env().cache; }
  template <class T> void upload(DeviceBuffer<T>& b, const std::vector<T>& data) { b.upload(ctx(), queue(), data); }
  template <class T> std::vector<T> download(const DeviceBuffer<T>& b, std::size_t n) { return b.download(queue(), n); }
};

} // namespace clr::test
