// The input format of the scene-loading fuzzer (tests/fuzz/fuzz_scene.cpp) and
// of its regression replay (tests/stability/test_fuzz_regressions.cpp):
//
//   <scene JSON> [ "\n#@obj\n" <mesh.obj> [ "\n#@mtl\n" <mesh.mtl> ] ]
//
// The parts are written as scene.json, mesh.obj and mesh.mtl into one
// directory, so a scene refers to its mesh as "mesh.obj" and the OBJ to its
// materials as "mtllib mesh.mtl". Then clr::load_scene_file(scene.json).
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace clr::fuzz {

inline constexpr std::string_view kObjSeparator = "\n#@obj\n";
inline constexpr std::string_view kMtlSeparator = "\n#@mtl\n";

struct FuzzParts {
  std::string_view json, obj, mtl;
};

inline FuzzParts split_fuzz_input(std::string_view data) {
  FuzzParts p;
  std::size_t o = data.find(kObjSeparator);
  p.json = data.substr(0, o);
  if (o == std::string_view::npos)
    return p;
  std::string_view rest = data.substr(o + kObjSeparator.size());
  std::size_t m = rest.find(kMtlSeparator);
  p.obj = rest.substr(0, m);
  if (m != std::string_view::npos)
    p.mtl = rest.substr(m + kMtlSeparator.size());
  return p;
}

inline void write_part(const std::filesystem::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), std::streamsize(text.size()));
}

// Writes the parts into `dir` (which must exist); returns the scene file.
// Absent parts leave no file behind, so "mesh.obj" is missing when the input
// has no OBJ part.
inline std::filesystem::path write_fuzz_files(const std::filesystem::path& dir, std::string_view data) {
  FuzzParts p = split_fuzz_input(data);
  write_part(dir / "scene.json", p.json);
  std::error_code ec;
  std::filesystem::remove(dir / "mesh.obj", ec);
  std::filesystem::remove(dir / "mesh.mtl", ec);
  if (data.find(kObjSeparator) != std::string_view::npos)
    write_part(dir / "mesh.obj", p.obj);
  if (!p.mtl.empty() || data.find(kMtlSeparator) != std::string_view::npos)
    write_part(dir / "mesh.mtl", p.mtl);
  return dir / "scene.json";
}

} // namespace clr::fuzz
