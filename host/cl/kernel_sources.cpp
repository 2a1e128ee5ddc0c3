// Expands #include "..." lines of the embedded kernel sources, so a program is
// one self-contained string: the program cache key covers every included line.
#include "cl/kernel_sources.hpp"

#include <set>
#include <sstream>
#include <stdexcept>

namespace clr {
namespace {

const EmbeddedFile* find_file(const std::string& name) {
  for (const EmbeddedFile& f : embedded_kernel_files())
    if (f.name == name)
      return &f;
  return nullptr;
}

// Returns the file name of an `#include "name"` line, or "" for other lines.
std::string included_name(const std::string& line) {
  std::size_t pos = line.find_first_not_of(" \t");
  if (pos == std::string::npos || line.compare(pos, 8, "#include") != 0)
    return "";
  std::size_t open = line.find('"', pos + 8);
  std::size_t close = open == std::string::npos ? open : line.find('"', open + 1);
  if (close == std::string::npos)
    return "";
  return line.substr(open + 1, close - open - 1);
}

void expand_into(const std::string& name, std::set<std::string>& seen, std::string& out) {
  if (!seen.insert(name).second)
    return; // every file once: headers need no include guards
  const EmbeddedFile* file = find_file(name);
  if (!file && !seen.empty() && seen.size() > 1) {
    // An include of a file compiled out of this build (CMake feature options):
    // fine inside an inactive #if, an error for the OpenCL compiler otherwise.
    out += "#error \"" + name + " is not part of this build\"\n";
    return;
  }
  if (!file)
    throw std::runtime_error("kernel source '" + name + "' is not embedded in this build");
  out += "#line 1 \"" + name + "\"\n";
  std::istringstream lines(file->text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    std::string inc = included_name(line);
    if (inc.empty()) {
      out += line;
      out += '\n';
      continue;
    }
    expand_into(inc, seen, out);
    // Keep compiler messages pointing at the right file and line.
    out += "#line " + std::to_string(number + 1) + " \"" + name + "\"\n";
  }
}

} // namespace

std::string expand_kernel_source(const std::string& name) {
  std::set<std::string> seen;
  std::string out;
  expand_into(name, seen, out);
  return out;
}

} // namespace clr
