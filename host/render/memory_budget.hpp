// The memory budget of a render (docs/reliability.md, "Memory"): the buffers a
// plan allocates, with the knob that sizes each, summed and compared before
// anything is allocated with the smallest of what the caller allows
// (--memory-limit), what the device reports and what the machine has.
// The feature plan (and the reference renderer) list the buffers; this file
// only adds them up, so `clraster plan` and the budget read the same numbers.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace clr {

struct PlannedBuffer {
  std::string name;
  std::uint64_t bytes = 0;
  std::string why;
  std::string knob = {}; // what sizes it, as the user sets it ("image size x samples (--width, render.samples)")
  bool host = false;     // a host copy; device buffers otherwise
};

// "512M" -> 512 MiB: a whole number with an optional K, M, G or T suffix
// (binary multiples, either case). Throws std::invalid_argument naming the
// problem for anything else: empty, a sign, a fraction, another suffix,
// zero, or a value beyond 2^64 - 1 bytes.
std::uint64_t parse_memory_size(std::string_view text);
// "1.50 GiB", "12.0 MiB", "512 bytes": for messages.
std::string format_bytes(std::uint64_t bytes);

// A cap and where it comes from ("--memory-limit", "available memory
// (MemAvailable)"); `bytes` UINT64_MAX: no cap.
struct MemoryCap {
  std::uint64_t bytes = UINT64_MAX;
  std::string source;
};
MemoryCap tighter(const MemoryCap& a, const MemoryCap& b);
// What the machine has now: MemAvailable from /proc/meminfo and, when
// RLIMIT_AS is set, the address space left under it; the smaller.
MemoryCap machine_memory();

struct MemoryCaps {
  MemoryCap total;        // every buffer, host and device
  MemoryCap device;       // device buffers (the device's global memory)
  MemoryCap single_alloc; // any one device buffer (the device's largest allocation)
};

std::uint64_t total_bytes(const std::vector<PlannedBuffer>& buffers);

// Throws clr::MemoryError, one line beginning with `what`, naming the largest
// buffer, its size, the budget, its source and the knob, when the buffers do
// not fit the caps.
void check_memory_budget(const std::string& what, const std::vector<PlannedBuffer>& buffers, const MemoryCaps& caps);

} // namespace clr
