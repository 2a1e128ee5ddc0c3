// Size parsing, the machine's memory, and the budget check itself.
#include "render/memory_budget.hpp"

#include "clraster/errors.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/resource.h>
#include <unistd.h>

namespace clr {
namespace {

int suffix_shift(char c) {
  switch (c) {
  case 'K':
  case 'k':
    return 10;
  case 'M':
  case 'm':
    return 20;
  case 'G':
  case 'g':
    return 30;
  case 'T':
  case 't':
    return 40;
  default:
    return -1;
  }
}

// MemAvailable in bytes, 0 when /proc/meminfo does not say.
std::uint64_t mem_available() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (meminfo >> key >> kib) {
    std::getline(meminfo, unit);
    if (key == "MemAvailable:")
      return kib * 1024;
  }
  long pages = sysconf(_SC_AVPHYS_PAGES), page = sysconf(_SC_PAGESIZE); // an older kernel: free memory
  return pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) : 0;
}

// The address space this process maps now (VmSize), 0 when unknown.
std::uint64_t address_space_in_use() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  long page = sysconf(_SC_PAGESIZE);
  return statm >> pages && page > 0 ? pages * std::uint64_t(page) : 0;
}

const PlannedBuffer* largest(const std::vector<PlannedBuffer>& buffers, bool device_only) {
  const PlannedBuffer* big = nullptr;
  for (const PlannedBuffer& b : buffers)
    if ((!device_only || !b.host) && (!big || b.bytes > big->bytes))
      big = &b;
  return big;
}

std::string describe(const PlannedBuffer& b) {
  return std::string(b.host ? "host buffer " : "buffer ") + b.name + ", " + format_bytes(b.bytes) +
         (b.knob.empty() ? "" : ", sized by " + b.knob);
}

[[noreturn]] void over(const std::string& what, const std::string& needs, std::uint64_t need, const MemoryCap& cap,
                       const PlannedBuffer& big) {
  std::string need_text = format_bytes(need), cap_text = format_bytes(cap.bytes);
  if (need_text == cap_text) // just over: rounded they read the same
    need_text = std::to_string(need) + " bytes", cap_text = std::to_string(cap.bytes) + " bytes";
  throw MemoryError(what + " needs " + need_text + " " + needs + " but the budget is " + cap_text + " (" + cap.source +
                        "); the largest is " + describe(big),
                    need, cap.bytes);
}

} // namespace

std::uint64_t parse_memory_size(std::string_view text) {
  std::string quoted = "'"; // built by append: GCC 12 warns (-Wrestrict, falsely) on "'" + std::string
  quoted.append(text.substr(0, 40)).append(text.size() > 40 ? "...'" : "'");
  std::size_t digits = 0;
  while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9')
    ++digits;
  if (digits == 0)
    throw std::invalid_argument("a size is a whole number of bytes with an optional K, M, G or T suffix, not " +
                                quoted);
  int shift = 0;
  if (digits < text.size()) {
    shift = digits + 1 == text.size() ? suffix_shift(text[digits]) : -1;
    if (shift < 0)
      throw std::invalid_argument("unknown size suffix in " + quoted + " (K, M, G or T: binary multiples)");
  }
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < digits; ++i) {
    const std::uint64_t digit = std::uint64_t(text[i] - '0');
    if (value > (UINT64_MAX - digit) / 10)
      throw std::invalid_argument("size " + quoted + " is too large");
    value = value * 10 + digit;
  }
  if (value == 0)
    throw std::invalid_argument("size " + quoted + " must be above zero");
  if (shift && value > (UINT64_MAX >> shift))
    throw std::invalid_argument("size " + quoted + " is too large");
  return value << shift;
}

std::string format_bytes(std::uint64_t bytes) {
  static const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  if (bytes < 1024)
    return std::to_string(bytes) + " bytes";
  double v = double(bytes) / 1024.0;
  int u = 0;
  while (v >= 1024.0 && u < 5)
    v /= 1024.0, ++u;
  char text[32];
  std::snprintf(text, sizeof text, v < 10 ? "%.2f %s" : v < 100 ? "%.1f %s" : "%.0f %s", v, units[u]);
  return text;
}

MemoryCap tighter(const MemoryCap& a, const MemoryCap& b) {
  return b.bytes < a.bytes ? b : a;
}

MemoryCap machine_memory() {
  MemoryCap cap;
  if (std::uint64_t available = mem_available())
    cap = {available, "available memory (MemAvailable)"};
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const std::uint64_t used = address_space_in_use();
    const std::uint64_t left = std::uint64_t(limit.rlim_cur) > used ? std::uint64_t(limit.rlim_cur) - used : 0;
    cap = tighter(cap, {left, "address space left under RLIMIT_AS"});
  }
  return cap;
}

std::uint64_t total_bytes(const std::vector<PlannedBuffer>& buffers) {
  std::uint64_t total = 0;
  for (const PlannedBuffer& b : buffers)
    total += b.bytes;
  return total;
}

void check_memory_budget(const std::string& what, const std::vector<PlannedBuffer>& buffers, const MemoryCaps& caps) {
  if (buffers.empty())
    return;
  const std::uint64_t total = total_bytes(buffers);
  if (total > caps.total.bytes)
    over(what, "(host + device)", total, caps.total, *largest(buffers, false));
  const PlannedBuffer* big = largest(buffers, true);
  if (!big)
    return;
  std::uint64_t device = 0;
  for (const PlannedBuffer& b : buffers)
    device += b.host ? 0 : b.bytes;
  if (device > caps.device.bytes)
    over(what, "of device memory", device, caps.device, *big);
  if (big->bytes > caps.single_alloc.bytes)
    throw MemoryError(what + ": " + describe(*big) + ", is over the device's largest allocation, " +
                          format_bytes(caps.single_alloc.bytes) + " (" + caps.single_alloc.source + ")",
                      big->bytes, caps.single_alloc.bytes);
}

} // namespace clr
