// Scene files (shared/docs/scene-format.md, "clraster-scene/1") in, a validated
// clr::Scene out: the file read by the shared reader (input_file.hpp), parsed
// with its duplicate-key and depth checks (json_text.hpp), the overrides
// applied (scene_override.cpp), then every section checked by its parser
// (scene_sections.hpp) and the objects built (scene_builder.hpp).
// Every problem is a one-line clr::SceneError "<file>: <json.path>: <reason>".
#include "scene/input_file.hpp"
#include "scene/json_reader.hpp"
#include "scene/json_text.hpp"
#include "scene/mesh_load.hpp"
#include "scene/model_scene.hpp"
#include "scene/scene_animation.hpp"
#include "scene/scene_builder.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_keys.hpp"
#include "scene/scene_load.hpp"
#include "scene/scene_sections.hpp"
#include "scene/scene_text.hpp"
#include "scene/scene_values.hpp"

namespace clr {
namespace {

namespace fs = std::filesystem;
namespace jr = json_reader;
namespace sections = scene_sections;
using nlohmann::json;

constexpr const char* format_id = "clraster-scene/1";

void check_format(const jr::Node& root) {
  const auto it = root.json().find("format");
  const jr::Node f(it == root.json().end() ? root.json() : *it, "format", root.file());
  if (it == root.json().end())
    f.fail("missing required key (expected \"" + std::string(format_id) + "\")");
  const std::string& s = f.string();
  if (s != format_id)
    f.fail(quote(s) + " is not a supported format (expected \"" + std::string(format_id) + "\")");
}

// The `import` elements; the one that asks for its file's camera gives the
// scene's, which the scene may then leave out (and may not have as well).
void import_models(const jr::Object& o, SceneBuilder& b, bool has_camera) {
  bool camera_imported = false;
  if (const auto imports = o.get("import"))
    for (const jr::Node& i : imports->elements())
      if (const std::optional<Camera> c = b.parse_import(i)) {
        const jr::Node at(i.json()["camera"], jr::child_path(i.path(), "camera"), i.file());
        if (has_camera)
          at.fail("is true, but the scene has a 'camera' too (choose one)");
        if (camera_imported)
          at.fail("is true for a second import (one camera per scene)");
        b.scene().camera = *c;
        camera_imported = true;
      }
  if (!has_camera && !camera_imported)
    o.require("camera"); // fails: a scene needs a camera
}

} // namespace

Scene load_scene_json(const json& doc, const fs::path& base_dir, const std::string& file_label,
                      const ReadLimits& limits) {
  check_json_depth(doc, file_label);
  const jr::Node root(doc, "", file_label);
  if (!doc.is_object())
    root.fail("a scene must be a JSON object, got " + jr::describe(doc));
  check_format(root);
  const jr::Object o(root, scene_keys::root);
  SceneBuilder b(base_dir, file_label, limits);
  Scene& scene = b.scene();
  const jr::Node image = o.require("image");
  scene.image = sections::parse_image(image);
  if (const auto r = o.get("render"))
    scene.render = sections::parse_render(*r);
  sections::check_image_size(image, scene.image, scene.render);
  const auto camera = o.get("camera");
  if (camera)
    scene.camera = sections::parse_camera(*camera);
  if (const auto m = o.get("materials"))
    b.parse_materials(*m);
  if (const auto lights = o.get("lights"))
    for (const jr::Node& l : lights->elements())
      scene.lights.push_back(sections::parse_light(l));
  if (const auto objects = o.get("objects"))
    for (const jr::Node& obj : objects->elements())
      b.parse_object(obj);
  import_models(o, b, camera.has_value());
  b.finish();
  check_scene_values(scene);
  sections::parse_animation(o, scene); // last: it moves the finished scene to time 0
  return std::move(scene);
}

// A mesh or model file (by its extension) is rendered as the scene that imports it.
Scene load_scene_file(const fs::path& path, const std::vector<std::string>& overrides, const ReadLimits& limits) {
  const std::string label = path.generic_string();
  const bool model = is_mesh_file(path);
  json doc = model ? model_scene_document(path, label, limits)
                   : parse_json_text(read_input_file(path, label, InputKind::scene, limits), label);
  for (const std::string& o : overrides)
    apply_override(doc, o, label);
  Scene scene = load_scene_json(doc, path.parent_path(), label, limits);
  if (!model) // a model file is among the sources already
    scene.source_files.insert(scene.source_files.begin(), path);
  return scene;
}

Scene load_scene_text(const std::string& json_text, const fs::path& base_dir, const std::string& label,
                      const std::vector<std::string>& overrides, const ReadLimits& limits) {
  if (json_text.size() > limits.scene_bytes)
    throw SceneError(label, "",
                     "scene text of " + std::to_string(json_text.size()) + " bytes is over the " +
                         std::to_string(limits.scene_bytes) + "-byte limit for scene files");
  json doc = parse_json_text(json_text, label);
  for (const std::string& o : overrides)
    apply_override(doc, o, label);
  return load_scene_json(doc, base_dir, label, limits);
}

} // namespace clr
