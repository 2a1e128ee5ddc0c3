// Measures the two candidate libraries for glTF/PLY loading (docs/formats.md):
// load time of each file given, and whether each loads or refuses it (the
// strictness on assimp-testmodels' broken files). Not part of the build:
// bench/formats/measure.sh compiles and runs it.
//   mesh_libraries FILE...   prints: file, assimp ms (median of 5) or its
//   error, tinygltf ms or its error (glTF files only)
#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace {

// Runs `load` five times; returns the median milliseconds, or the error text.
std::string timed(const std::function<std::string()>& load) {
  std::vector<double> ms;
  for (int i = 0; i < 5; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string error = load();
    if (!error.empty())
      return "FAIL " + error.substr(0, error.find('\n'));
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f ms", ms[2]);
  return buf;
}

std::string assimp_load(const std::string& file) {
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(file, aiProcess_ValidateDataStructure);
  if (!s)
    return importer.GetErrorString();
  if (s->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
    return "incomplete scene";
  return "";
}

std::string tinygltf_load(const std::string& file) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = file.size() > 4 && file.substr(file.size() - 4) == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, file)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, file);
  return ok ? "" : (err.empty() ? "refused" : err);
}

} // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string file = argv[i];
    const bool gltf = file.find(".gltf") != std::string::npos || file.find(".glb") != std::string::npos;
    std::printf("%s\tassimp: %s\ttinygltf: %s\n", file.c_str(), timed([&] { return assimp_load(file); }).c_str(),
                gltf ? timed([&] { return tinygltf_load(file); }).c_str() : "-");
  }
}
