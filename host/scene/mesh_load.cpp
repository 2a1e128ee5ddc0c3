#include "scene/mesh_load.hpp"

#include "scene/mesh_assimp.hpp"
#include "scene/mesh_obj.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_text.hpp"

#include <algorithm>
#include <cctype>
#include <string_view>

namespace clr {
namespace {

using Loader = MeshData (*)(const std::filesystem::path&, const std::string&, const ReadLimits&);

struct MeshFormat {
  std::string_view extension; // lower case, with the dot
  std::string_view name;
  Loader load;
};

const MeshFormat formats[] = {
    {".obj", "Wavefront OBJ", load_obj},
    {".gltf", "glTF 2.0", load_model_mesh},
    {".glb", "binary glTF 2.0", load_model_mesh},
    {".ply", "PLY", load_model_mesh},
};

std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

} // namespace

std::string supported_mesh_formats() {
  std::string out;
  for (const MeshFormat& f : formats)
    out += (out.empty() ? "" : ", ") + quote(f.extension) + " (" + std::string(f.name) + ")";
  return out;
}

MeshData load_mesh(const std::filesystem::path& file, const std::string& label, const ReadLimits& limits) {
  const std::string ext = lower_extension(file);
  for (const MeshFormat& f : formats)
    if (f.extension == ext)
      return f.load(file, label, limits);
  throw SceneError(label, "",
                   (ext.empty() ? std::string("no file extension") : "unsupported mesh format " + quote(ext)) +
                       " (meshes are read from " + supported_mesh_formats() + ")");
}

} // namespace clr
