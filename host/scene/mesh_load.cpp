#include "scene/mesh_load.hpp"
#include "image/message_text.hpp"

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
  bool has_scene; // a node hierarchy, lights and cameras (read_model_file)
};

const MeshFormat formats[] = {
    {".obj", "Wavefront OBJ", load_obj, false},
    {".gltf", "glTF 2.0", load_model_mesh, true},
    {".glb", "binary glTF 2.0", load_model_mesh, true},
    {".ply", "PLY", load_model_mesh, true},
};

} // namespace

std::string supported_mesh_formats() {
  std::string out;
  for (const MeshFormat& f : formats)
    out += (out.empty() ? "" : ", ") + quote(f.extension) + " (" + std::string(f.name) + ")";
  return out;
}

static const MeshFormat& format_of(const std::filesystem::path& file, const std::string& label) {
  const std::string ext = lower_extension(file);
  for (const MeshFormat& f : formats)
    if (f.extension == ext)
      return f;
  throw SceneError(label, "",
                   (ext.empty() ? std::string("no file extension") : "unsupported mesh format " + quote(ext)) +
                       " (meshes are read from " + supported_mesh_formats() + ")");
}

MeshData load_mesh(const std::filesystem::path& file, const std::string& label, const ReadLimits& limits) {
  return format_of(file, label).load(file, label, limits);
}

ModelFile load_model(const std::filesystem::path& file, const std::string& label, const ReadLimits& limits) {
  if (format_of(file, label).has_scene)
    return read_model_file(file, label, limits);
  ModelFile m;
  m.label = label;
  m.meshes.push_back(load_mesh(file, label, limits));
  m.files = m.meshes[0].material_files;
  m.warnings = m.meshes[0].warnings;
  m.instances.push_back({0, glm::dmat4(1.0)});
  return m;
}

bool is_mesh_file(const std::filesystem::path& file) {
  const std::string ext = lower_extension(file);
  return std::any_of(std::begin(formats), std::end(formats), [&](const MeshFormat& f) { return f.extension == ext; });
}

} // namespace clr
