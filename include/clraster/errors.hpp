// The exceptions the clraster library throws, by what went wrong. Catch
// clr::Error for all of them; each message is one line.
//   SceneError   the input: a scene file, mesh or in-memory scene is malformed or
//                out of range (file, JSON path or line, reason)
//   DeviceError  the OpenCL side: no platform or device, a runtime that cannot
//                start, a kernel build or launch that failed, device memory
// Programming errors (render_frame before prepare) are std::logic_error.
#pragma once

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

} // namespace clr
