// The kernel sources compiled into the binary (cmake/EmbedKernels.cmake) and
// the expansion of their #include lines, so a program is built from one
// self-contained string (which is also what the program cache hashes).
#pragma once

#include <string>
#include <vector>

namespace clr {

struct EmbeddedFile {
  std::string name; // path relative to kernels/, e.g. "lib/math.clh"
  std::string text;
};

const std::vector<EmbeddedFile>& embedded_kernel_files();

// Returns `name` with every `#include "x"` replaced by the embedded file x
// (each file at most once). Throws std::runtime_error for a missing include.
std::string expand_kernel_source(const std::string& name);

} // namespace clr
