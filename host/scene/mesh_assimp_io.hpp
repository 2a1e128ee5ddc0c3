// The files assimp opens while it loads a model (host/scene/mesh_assimp.cpp),
// each read through read_input_bytes, as every input of a scene is: regular
// files only, the mesh size cap, the OS's reason on failure.
#pragma once

#include "clraster/clraster.hpp"

#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <filesystem>
#include <string>
#include <vector>

namespace clr {

// The files assimp opens, each read by read_input_bytes (regular files only,
// the mesh size cap, the OS's reason); the first failure is kept for the
// message, since assimp's own says only "could not open".
class CheckedFiles : public Assimp::IOSystem {
public:
  CheckedFiles(const std::filesystem::path& model, const std::string& label, const ReadLimits& limits)
      : model_(model), label_(label), limits_(limits) {}

  // The model itself "exists" whatever it is, so that Open() gives the reason it cannot be read.
  bool Exists(const char* file) const override;
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override;
  void Close(Assimp::IOStream* stream) override { delete stream; }

  std::vector<std::filesystem::path> read; // files the model names, in order
  std::string failure;                     // why the first file that could not be read was not

private:
  // A file beside the model is named relative to the model's label.
  std::string label_of(const std::filesystem::path& path) const;

  std::filesystem::path model_;
  std::string label_;
  ReadLimits limits_;
};

} // namespace clr
