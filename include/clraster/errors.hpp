// The exceptions the clraster library throws, by what went wrong. Catch
// clr::Error for all of them; each message is one line.
//   SceneError   the input: a scene file, mesh or in-memory scene is malformed or
//                out of range (file, JSON path or line, reason)
//   DeviceError  the OpenCL side: no platform or device, a runtime that cannot
//                start, a kernel build or launch that failed
//   MemoryError  a render over its memory budget (found before it starts), or
//                an allocation the OpenCL runtime or the host refused
// Programming errors (render_frame before prepare) are std::logic_error.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace clr {

class Error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// "scenes/a.json: objects[2].material: unknown material 'glas'"
class SceneError : public Error {
public:
  SceneError(const std::string& file, const std::string& where, const std::string& reason)
      : Error(file + ": " + (where.empty() ? "" : where + ": ") + reason), file_(file), where_(where), reason_(reason) {
  }
  const std::string& file() const { return file_; }     // the file (or in-memory label) at fault
  const std::string& where() const { return where_; }   // JSON path ("lights[1].cutoff") or "line 12"; may be empty
  const std::string& reason() const { return reason_; } // what is wrong with it

private:
  std::string file_, where_, reason_;
};

class DeviceError : public Error {
public:
  explicit DeviceError(const std::string& message, int code = 0) : Error(message), code_(code) {}
  int code() const { return code_; } // the OpenCL error code (CL_*), 0 when none applies

private:
  int code_;
};

// "render needs 1.2 GiB (host + device) but the budget is 512 MiB (--memory-limit): ..."
// needed() and budget() are 0 when not known (an allocation refused at run time).
class MemoryError : public Error {
public:
  explicit MemoryError(const std::string& message, std::uint64_t needed = 0, std::uint64_t budget = 0, int code = 0)
      : Error(message), needed_(needed), budget_(budget), code_(code) {}
  std::uint64_t needed() const { return needed_; } // bytes the render (or the allocation) needed
  std::uint64_t budget() const { return budget_; } // bytes it was allowed
  int code() const { return code_; }               // the OpenCL error code (CL_*), 0 when none applies

private:
  std::uint64_t needed_, budget_;
  int code_;
};

} // namespace clr
