// The one way clraster writes a file (images, diff images, program cache
// binaries, cache seals): the whole content is written to an unnamed or
// temporary file in the target's directory, every write, fsync and close is
// checked, and only then is it renamed over the target. So a failed write
// (disk full, I/O error, quota, permission, a signal) leaves an existing file
// byte for byte as it was and leaves no temporary file; a reader, or a
// concurrent writer, only ever sees a complete file.
//
// Errors are FileWriteError, one line: "cannot write PATH: REASON", PATH as
// the caller spelled it (never the temporary name), REASON the OS's
// (strerror) where the OS gave one.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace clr {

class FileWriteError : public std::runtime_error {
public:
  FileWriteError(const std::filesystem::path& path, const std::string& reason);
};

// Replaces (or creates) `path` with `bytes`. A symlink is followed (the file
// it names is replaced; a loop is an error). An existing target that is not
// a regular file (a directory, FIFO, device, socket) is refused. A new file
// gets mode 0666 minus the umask; a replaced file keeps its mode.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

// Throws FileWriteError unless `output` is none of `inputs` (compared as
// files, by device and inode after following symlinks, not by spelling):
// a render must never overwrite its scene, a mesh or a material file.
// `what` names the inputs in the message ("an input of this render").
void refuse_to_overwrite_inputs(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs);

// What kind of file `path` is, in words ("a directory", "a FIFO (named pipe)", ...), or ""
// for a regular file or a path that does not exist.
std::string non_regular_kind(const std::filesystem::path& path);

} // namespace clr
