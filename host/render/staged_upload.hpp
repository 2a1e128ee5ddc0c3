// A record list written to a device buffer without blocking, once per frame:
// the list stays here until the frame's blocking read-back has passed the
// write in the queue. A list equal to the one the buffer already holds is not
// written again (a still camera: each write is a queued command the first
// kernel waits behind).
#pragma once

#include "cl/device_buffer.hpp"

#include <CL/opencl.hpp>
#include <cstring>
#include <vector>

namespace clr {

template <class T> class Staged {
public:
  void send(cl::Context& ctx, cl::CommandQueue& q, DeviceBuffer<T>& buffer, std::vector<T> fresh) {
    bool held = sent_to_ && sent_to_ == buffer.buffer()() && fresh.size() == data_.size() &&
                (fresh.empty() || std::memcmp(fresh.data(), data_.data(), fresh.size() * sizeof(T)) == 0);
    if (held)
      return;
    data_ = std::move(fresh);
    buffer.upload_async(ctx, q, data_);
    sent_to_ = buffer.buffer()();
  }
  // Forgets what was sent (a new scene's records are written whatever the buffer holds).
  void reset() { *this = Staged{}; }

private:
  std::vector<T> data_;
  cl_mem sent_to_ = nullptr; // the buffer that holds data_, or none
};

} // namespace clr
