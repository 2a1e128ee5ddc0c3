// The one file reader of scene loading (scene JSON, OBJ and MTL, and the mesh
// formats that join them): a path in, its whole text out, or a one-line
// SceneError "<file>: <reason>". Only regular files are read (a directory,
// FIFO, device or socket is refused before anything is read, and a FIFO is
// never waited on); each kind of file has a size cap (ReadLimits); an OS
// failure gives the OS's reason (strerror: permission denied, symlink loop).
// Every text format treats a byte-order mark alike: a UTF-8 one is dropped,
// a UTF-16 or UTF-32 one is an error (the loaders read UTF-8 only).
#pragma once

#include "scene/read_limits.hpp"
#include "scene/scene_error.hpp"

#include <filesystem>
#include <string>

namespace clr {

enum class InputKind { scene, mesh, material };

// "scene file", "mesh file", "material file": how messages name a kind.
const char* input_kind_name(InputKind kind);

// A file that could not be read at all. `reason()` lets a caller that names
// the file elsewhere (an OBJ's mtllib line) word the message its own way.
class InputFileError : public SceneError {
public:
  InputFileError(const std::string& label, const std::string& reason)
      : SceneError(label, "", reason), reason_(reason) {}
  const std::string& reason() const { return reason_; }

private:
  std::string reason_;
};

// The text of `path` (without a UTF-8 byte-order mark); `label` names the file
// in messages. Throws InputFileError.
std::string read_input_file(const std::filesystem::path& path, const std::string& label, InputKind kind,
                            const ReadLimits& limits);

// The same for a binary file (a glTF buffer, a .glb, a binary PLY): the bytes
// as they are, a byte-order mark included.
std::string read_input_bytes(const std::filesystem::path& path, const std::string& label, InputKind kind,
                             const ReadLimits& limits);

} // namespace clr
