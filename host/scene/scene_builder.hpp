// Builds a clr::Scene from its materials and objects: each mesh file is
// loaded once (by canonical path), each distinct primitive generated once,
// objects with the same geometry and normals mode share one Mesh, and every
// mesh's material indices are remapped into Scene::materials (the scene's
// named materials, then each mesh file's, then the default material).
#pragma once

#include "scene/json_reader.hpp"
#include "scene/material_maps.hpp"
#include "scene/mesh_assimp.hpp"
#include "scene/mesh_data.hpp"
#include "scene/primitive_generator.hpp"
#include "scene/read_limits.hpp"
#include "scene/scene.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace clr {

class SceneBuilder {
public:
  // Relative mesh paths resolve against `base_dir`; `file` names the scene in messages.
  SceneBuilder(const std::filesystem::path& base_dir, const std::string& file, const ReadLimits& limits);

  Scene& scene() { return scene_; }
  void parse_materials(const json_reader::Node& node); // the `materials` object
  void parse_object(const json_reader::Node& node);    // one element of `objects`
  // One element of `import` (scene_import.cpp): the model file's node
  // instances become objects, its lights join the scene's; returns the
  // file's first camera when the element asks for it.
  std::optional<Camera> parse_import(const json_reader::Node& node);
  // Adds the default material and gives every object its final mesh; call once, last.
  void finish();

private:
  // An object parsed but not yet given its final mesh: the index of the default
  // material is known only once every mesh file has added its materials.
  struct PendingObject {
    std::string path;     // JSON path, for messages
    std::string geometry; // key into geometry_
    NormalSource normals = NormalSource::file_or_area;
    std::optional<std::uint32_t> material; // scene-level override
    // `alpha_mode` on a mesh object: its faces use copies of the file's
    // materials with that mode, starting here in Scene::materials.
    std::optional<std::uint32_t> file_material_base;
    std::optional<Cull> cull;
    std::optional<bool> casts_shadows;
    Object object;
  };

  // Geometry shared between objects: a loaded mesh file (its materials start
  // at material_base in Scene::materials) or a generated primitive.
  struct Geometry {
    std::optional<MeshData> file;
    std::uint32_t material_base = 0;
    std::optional<Mesh> primitive; // tri_material = MeshData::kDefaultMaterial
  };

  // A file a scene names: resolved against base_dir_, labelled for messages,
  // and the key that is the same for every path to it.
  struct FileRef {
    std::filesystem::path path;
    std::string label, key;
  };
  FileRef file_ref(const json_reader::Node& node, const std::string& what) const;
  std::string primitive_kind(const json_reader::Node& node) const;
  PendingObject parse_object_settings(const json_reader::Object& o) const;
  std::uint32_t material_reference(const json_reader::Node& node) const;
  std::string mesh_geometry(const json_reader::Object& o, NormalSource normals);
  void add_mesh_file(const json_reader::Node& node, const std::filesystem::path& path, const std::string& label,
                     const std::string& key);
  std::string primitive_geometry(const json_reader::Object& o, const std::string& kind, NormalSource normals);
  std::shared_ptr<const Mesh> final_mesh(const PendingObject& p);
  void apply_file_alpha_mode(const json_reader::Object& o, PendingObject& p);
  void warn_unknown_materials(const PendingObject& p);
  void warn_unsampled_maps(const PendingObject& p);
  bool is_transparent(const Object& object) const;
  std::vector<std::string> import_geometry(const FileRef& file, ModelFile& model);

  std::filesystem::path base_dir_;
  std::string file_;
  ReadLimits limits_;
  Scene scene_;
  std::map<std::string, std::uint32_t> material_index_;
  std::map<std::string, Geometry> geometry_;
  std::map<std::string, std::vector<std::string>> unknown_materials_;
  std::map<std::string, std::shared_ptr<const Mesh>> meshes_;
  std::map<std::string, std::uint32_t> alpha_variants_;            // geometry + alpha mode -> its materials' base
  std::map<std::string, std::shared_ptr<const ModelFile>> models_; // imported files, meshes moved to geometry_
  std::map<std::string, std::vector<std::string>> mesh_keys_;      // per imported file: its meshes' geometry keys
  std::set<std::string> warned_;
  std::vector<PendingObject> pending_;
  PrimitiveGenerator primitives_;
  std::uint32_t default_material_ = 0;
  TextureCache textures_;
};

} // namespace clr
