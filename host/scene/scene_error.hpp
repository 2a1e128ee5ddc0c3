// The one error type of scene loading: a one-line message naming the file,
// the JSON path of the key (or the OBJ line) and the reason, e.g.
//   scenes/a.json: objects[2].material: unknown material 'glas'
#pragma once

#include <stdexcept>
#include <string>

namespace clr {

class SceneError : public std::runtime_error {
public:
  SceneError(const std::string& file, const std::string& where, const std::string& reason)
      : std::runtime_error(file + ": " + (where.empty() ? "" : where + ": ") + reason) {}
};

} // namespace clr
