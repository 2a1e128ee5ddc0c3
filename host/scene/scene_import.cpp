// The scene's `import` (docs/scene-format-extensions.md, "Model files"): a
// model file's scene as objects, one per (node, mesh) instance with the
// node's world transform after the import's own, each glTF primitive a mesh
// shared between the instances that use it; the file's lights join the
// scene's and its first camera can be the scene's, both moved by the import's
// transform. An OBJ imports as its one mesh.
#include "scene/mesh_load.hpp"
#include "scene/scene_builder.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_keys.hpp"
#include "scene/scene_text.hpp"
#include "scene/scene_values.hpp"

namespace clr {
namespace {

namespace fs = std::filesystem;
namespace jr = json_reader;

glm::dvec3 transform_direction(const glm::dmat4& t, const glm::dvec3& d) {
  const glm::dvec3 out = glm::dmat3(t) * d;
  return glm::length(out) > 0 ? glm::normalize(out) : d;
}

Light moved(Light l, const glm::dmat4& t) {
  l.position = glm::dvec3(t * glm::dvec4(l.position, 1.0));
  l.direction = transform_direction(t, l.direction);
  return l;
}

Camera moved(Camera c, const glm::dmat4& t) {
  c.eye = glm::dvec3(t * glm::dvec4(c.eye, 1.0));
  c.target = glm::dvec3(t * glm::dvec4(c.target, 1.0));
  c.up = transform_direction(t, c.up);
  return c;
}

} // namespace

std::vector<std::string> SceneBuilder::import_geometry(const FileRef& file, ModelFile& model) {
  std::vector<std::string> keys;
  scene_.source_files.push_back(file.path);
  scene_.source_files.insert(scene_.source_files.end(), model.files.begin(), model.files.end());
  scene_.warnings.insert(scene_.warnings.end(), model.warnings.begin(), model.warnings.end());
  for (std::size_t i = 0; i < model.meshes.size(); ++i) {
    Geometry g;
    g.material_base = static_cast<std::uint32_t>(scene_.materials.size());
    for (const Material& m : model.meshes[i].materials)
      scene_.materials.push_back(m);
    g.file = std::move(model.meshes[i]);
    keys.push_back("model:" + file.key + "#" + std::to_string(i));
    geometry_[keys.back()] = std::move(g);
  }
  return keys;
}

std::optional<Camera> SceneBuilder::parse_import(const jr::Node& node) {
  if (!node.json().is_object())
    node.fail("expected an object, got " + jr::describe(node.json()));
  const jr::Object o(node, scene_keys::import_entry);
  const jr::Node file_node = o.require("file");
  const FileRef file = file_ref(file_node, "file");
  auto& model = models_[file.key];
  if (!model) {
    ModelFile m;
    try {
      m = load_model(file.path, file.label, limits_);
    } catch (const SceneError& e) {
      file_node.fail(e.what());
    }
    mesh_keys_[file.key] = import_geometry(file, m);
    m.meshes.clear(); // moved into geometry_
    model = std::make_shared<const ModelFile>(std::move(m));
  }
  const PendingObject settings = parse_object_settings(o);
  const glm::dmat4 transform = settings.object.model;
  for (const ModelInstance& inst : model->instances) {
    PendingObject p = settings;
    p.geometry = mesh_keys_.at(file.key)[inst.mesh];
    p.object.model = transform * inst.world;
    check_transform_scale(p.object.model, file_, node.path() + " (a node of " + file.label + ")");
    if (p.normals == NormalSource::mesh && !geometry_.at(p.geometry).file->all_corners_have_normals())
      o.require("normals").fail(file.label + ": " + geometry_.at(p.geometry).file->first_corner_without_normal +
                                ": has no normals, but \"mesh\" needs them");
    pending_.push_back(std::move(p));
  }
  const auto lights = o.get("lights");
  if (!lights || lights->boolean())
    for (const Light& l : model->lights)
      scene_.lights.push_back(moved(l, transform));
  const auto camera = o.get("camera");
  if (!camera || !camera->boolean())
    return std::nullopt;
  if (model->cameras.empty())
    camera->fail(file.label + " has no camera");
  return moved(model->cameras[0].camera, transform);
}

} // namespace clr
