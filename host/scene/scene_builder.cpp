#include "scene/scene_builder.hpp"

#include "scene/mesh_load.hpp"
#include "scene/primitives.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_keys.hpp"
#include "scene/scene_sections.hpp"
#include "scene/scene_text.hpp"

#include <algorithm>

namespace clr {
namespace {

namespace fs = std::filesystem;
namespace jr = json_reader;
namespace keys = scene_keys;

NormalSource parse_normals(const jr::Node& node) {
  return node.choose<NormalSource>({{"mesh", NormalSource::mesh},
                                    {"average", NormalSource::average},
                                    {"area", NormalSource::area},
                                    {"angle", NormalSource::angle}});
}

const char* normals_name(NormalSource n) {
  switch (n) {
  case NormalSource::file_or_area:
    return "default";
  case NormalSource::mesh:
    return "mesh";
  case NormalSource::average:
    return "average";
  case NormalSource::area:
    return "area";
  case NormalSource::angle:
    break;
  }
  return "angle";
}

} // namespace

SceneBuilder::SceneBuilder(const fs::path& base_dir, const std::string& file, const ReadLimits& limits)
    : base_dir_(base_dir), file_(file), limits_(limits) {
  scene_.path = file;
}

void SceneBuilder::parse_materials(const jr::Node& node) {
  if (!node.json().is_object())
    node.fail("expected an object of named materials, got " + jr::describe(node.json()));
  for (const auto& [name, value] : node.json().items()) {
    if (jr::is_extension_key(name))
      continue; // free for extensions and comments here too
    const jr::Node m(value, jr::child_path(node.path(), name), file_);
    if (name.empty())
      m.fail("a material needs a non-empty name");
    material_index_[name] = static_cast<std::uint32_t>(scene_.materials.size());
    scene_.materials.push_back(scene_sections::parse_material(m, name, base_dir_, textures_));
  }
}

void SceneBuilder::parse_object(const jr::Node& node) {
  if (!node.json().is_object())
    node.fail("expected an object, got " + jr::describe(node.json()));
  const bool has_mesh = node.json().contains("mesh"), has_primitive = node.json().contains("primitive");
  if (has_mesh == has_primitive)
    node.fail(has_mesh ? "has both 'mesh' and 'primitive' (choose one)" : "needs either 'mesh' or 'primitive'");
  const std::string kind = has_primitive ? primitive_kind(node) : "mesh";
  const std::vector<std::string_view> params = keys::primitive_parameters(kind);
  for (const jr::KeySpec& key : keys::any_primitive_parameter)
    if (std::find(params.begin(), params.end(), key.name) == params.end())
      jr::reject_key(node, key.name,
                     has_mesh                           ? "applies only to primitives"
                     : key.name.rfind("alpha_", 0) == 0 ? "applies only to mesh objects (it sets the alpha mode of "
                                                          "the mesh file's materials; a primitive's is its "
                                                          "material's alpha_mode)"
                                                        : "does not apply to a " + kind);
  const jr::Object o(node, keys::object(kind));
  PendingObject p = parse_object_settings(o);
  p.geometry = has_mesh ? mesh_geometry(o, p.normals) : primitive_geometry(o, kind, p.normals);
  apply_file_alpha_mode(o, p);
  pending_.push_back(std::move(p));
}

// `alpha_mode` (and `alpha_cutoff`) on a mesh object: the alpha mode of the
// materials its file defines (an MTL has no statement for it, so a `map_d`
// there blends unless the scene says "mask"; a glTF's own modes are
// replaced). Each file and mode gets one set of material copies, named
// `<material> [alpha_mode <mode>]`; objects of the same file without the key
// keep the originals.
void SceneBuilder::apply_file_alpha_mode(const jr::Object& o, PendingObject& p) {
  const auto mode_node = o.get("alpha_mode");
  const auto cutoff_node = o.get("alpha_cutoff");
  if (!mode_node) {
    if (cutoff_node)
      cutoff_node->fail("alpha_cutoff needs alpha_mode \"mask\"");
    return;
  }
  const Geometry& g = geometry_.at(p.geometry); // a mesh file's (primitives reject the key)
  if (p.material)
    mode_node->fail("applies to the mesh file's own materials, which `material` replaces: set alpha_mode on "
                    "that material instead");
  const std::string mode = mode_node->string();
  const AlphaMode alpha_mode = mode_node->choose<AlphaMode>(
      {{"blend", AlphaMode::blend}, {"opaque", AlphaMode::opaque}, {"mask", AlphaMode::mask}});
  if (cutoff_node && alpha_mode != AlphaMode::mask)
    cutoff_node->fail("alpha_cutoff needs alpha_mode \"mask\"");
  const float cutoff = cutoff_node ? static_cast<float>(cutoff_node->number()) : Material{}.alpha_cutoff;
  const std::string key = p.geometry + " alpha_mode=" + mode + " alpha_cutoff=" + std::to_string(cutoff);
  auto [it, added] = alpha_variants_.try_emplace(key, static_cast<std::uint32_t>(scene_.materials.size()));
  if (added)
    for (Material m : g.file->materials) {
      m.alpha_mode = alpha_mode;
      m.alpha_cutoff = alpha_mode == AlphaMode::mask ? cutoff : Material{}.alpha_cutoff;
      m.name += " [alpha_mode " + mode + "]";
      scene_.materials.push_back(std::move(m));
    }
  p.file_material_base = it->second;
}

void SceneBuilder::finish() {
  default_material_ = static_cast<std::uint32_t>(scene_.materials.size());
  Material fallback;
  fallback.name = "(default)";
  scene_.materials.push_back(fallback);
  for (PendingObject& p : pending_) {
    p.object.mesh = final_mesh(p);
    if (p.material)
      p.object.material_override = static_cast<std::int32_t>(*p.material);
    else
      warn_unknown_materials(p);
    p.object.transparent = is_transparent(p.object);
    warn_unsampled_maps(p);
    p.object.cull = p.cull.value_or(p.object.transparent ? Cull::none : Cull::back);
    p.object.casts_shadows = p.casts_shadows.value_or(!p.object.transparent);
    scene_.objects.push_back(std::move(p.object));
  }
  scene_.source_files.insert(scene_.source_files.end(), textures_.files().begin(), textures_.files().end());
}

std::string SceneBuilder::primitive_kind(const jr::Node& node) const {
  const jr::Node k(node.json()["primitive"], jr::child_path(node.path(), "primitive"), file_);
  return k.choice({"plane", "cube", "sphere", "torus", "cylinder"});
}

SceneBuilder::PendingObject SceneBuilder::parse_object_settings(const jr::Object& o) const {
  PendingObject p;
  p.path = o.node().path();
  if (const auto m = o.get("material"))
    p.material = material_reference(*m);
  if (const auto t = o.get("transform"))
    p.object.model = scene_sections::parse_transform(*t);
  if (const auto s = o.get("shading"))
    p.object.shading =
        s->choose<Shading>({{"flat", Shading::flat}, {"gouraud", Shading::gouraud}, {"phong", Shading::phong}});
  if (const auto n = o.get("normals"))
    p.normals = parse_normals(*n);
  if (const auto c = o.get("cull"))
    p.cull = c->choose<Cull>({{"back", Cull::back}, {"none", Cull::none}});
  if (const auto c = o.get("casts_shadows"))
    p.casts_shadows = c->boolean();
  return p;
}

std::uint32_t SceneBuilder::material_reference(const jr::Node& node) const {
  const std::string& name = node.string();
  const auto it = material_index_.find(name);
  if (it != material_index_.end())
    return it->second;
  std::vector<std::string_view> names;
  for (const auto& [n, i] : material_index_)
    names.push_back(n);
  if (const auto best = jr::closest(name, names))
    node.fail("unknown material " + quote(name) + " (did you mean " + quote(*best) + "?)");
  std::string list;
  for (const std::string_view n : names)
    list += (list.empty() ? "" : ", ") + quote(n);
  node.fail("unknown material " + quote(name) +
            (names.empty() ? " (the scene defines no materials)" : " (the scene defines " + list + ")"));
}

SceneBuilder::FileRef SceneBuilder::file_ref(const jr::Node& node, const std::string& what) const {
  const std::string& rel = node.string();
  if (rel.empty())
    node.fail("empty " + what + " path");
  FileRef f;
  f.path = fs::path(rel).is_absolute() ? fs::path(rel) : base_dir_ / rel;
  f.label = f.path.lexically_normal().generic_string();
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(f.path, ec);
  f.key = ec ? f.label : canonical.generic_string();
  return f;
}

// Loads the mesh file once per file and returns its geometry key.
std::string SceneBuilder::mesh_geometry(const jr::Object& o, NormalSource normals) {
  const jr::Node node = o.require("mesh");
  const FileRef file = file_ref(node, "mesh");
  const std::string key = "file:" + file.key;
  if (!geometry_.count(key))
    add_mesh_file(node, file.path, file.label, key);
  const MeshData& data = *geometry_.at(key).file;
  if (normals == NormalSource::mesh && !data.all_corners_have_normals())
    o.require("normals").fail(data.label + ": " + data.first_corner_without_normal +
                              ": a face corner has no normal (vn), but \"mesh\" needs one on every corner");
  return key;
}

void SceneBuilder::add_mesh_file(const jr::Node& node, const fs::path& path, const std::string& label,
                                 const std::string& key) {
  Geometry g;
  try {
    g.file = load_mesh(path, label, limits_);
  } catch (const SceneError& e) {
    node.fail(e.what()); // "<scene>: objects[i].mesh: <mesh>: line n: reason"
  }
  scene_.source_files.push_back(path);
  scene_.source_files.insert(scene_.source_files.end(), g.file->material_files.begin(), g.file->material_files.end());
  scene_.warnings.insert(scene_.warnings.end(), g.file->warnings.begin(), g.file->warnings.end());
  g.material_base = static_cast<std::uint32_t>(scene_.materials.size());
  for (const Material& m : g.file->materials)
    scene_.materials.push_back(m);
  for (const std::string& name : g.file->unknown_materials)
    unknown_materials_[key].push_back(name);
  geometry_.emplace(key, std::move(g));
}

std::string SceneBuilder::primitive_geometry(const jr::Object& o, const std::string& kind, NormalSource normals) {
  std::string key = "primitive:" + kind;
  for (const std::string_view param : keys::primitive_parameters(kind))
    if (const auto v = o.get(param))
      key += " " + std::string(param) + "=" + v->json().dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  key += std::string(" normals=") + normals_name(normals);
  if (!geometry_.count(key)) {
    Geometry g;
    g.primitive = primitives_.generate(o, kind);
    if (normals != NormalSource::file_or_area && normals != NormalSource::mesh)
      weld_and_recompute_normals(*g.primitive, weighting_of(normals));
    std::fill(g.primitive->tri_material.begin(), g.primitive->tri_material.end(), MeshData::kDefaultMaterial);
    geometry_.emplace(key, std::move(g));
  }
  return key;
}

// The object's mesh, shared by every object with the same geometry and
// normals mode: tri_material holds the file's materials (or the default) as
// Scene::materials indices; a scene-level `material` is the object's
// material_override and leaves the shared mesh alone.
std::shared_ptr<const Mesh> SceneBuilder::final_mesh(const PendingObject& p) {
  std::string key = p.geometry + " normals=" + normals_name(p.normals);
  if (p.file_material_base)
    key += " materials=" + std::to_string(*p.file_material_base);
  if (const auto it = meshes_.find(key); it != meshes_.end())
    return it->second;
  const Geometry& g = geometry_.at(p.geometry);
  const bool textured =
      std::any_of(scene_.materials.begin(), scene_.materials.end(), [](const Material& m) { return m.maps.any(); });
  Mesh mesh = g.file ? build_mesh(*g.file, p.normals, textured) : *g.primitive;
  const std::uint32_t base = p.file_material_base.value_or(g.material_base);
  for (std::uint32_t& m : mesh.tri_material)
    m = m == MeshData::kDefaultMaterial ? default_material_ : base + m;
  auto shared = std::make_shared<const Mesh>(std::move(mesh));
  meshes_.emplace(key, shared);
  return shared;
}

// Texture maps that will not show: on a mesh without texture coordinates.
void SceneBuilder::warn_unsampled_maps(const PendingObject& p) {
  const Object& o = p.object;
  bool maps = false;
  for (std::size_t t = 0; t < o.mesh->triangles.size() && !maps; ++t)
    maps = scene_.materials[o.material_of(t)].maps.any();
  if (!maps)
    return;
  if (o.mesh->uvs.empty())
    scene_.warnings.push_back(file_ + ": " + p.path +
                              ": its material has texture maps but its mesh has no texture coordinates (the maps "
                              "are sampled at u = v = 0)");
}

void SceneBuilder::warn_unknown_materials(const PendingObject& p) {
  const auto it = unknown_materials_.find(p.geometry);
  if (it == unknown_materials_.end())
    return;
  for (const std::string& name : it->second) {
    const std::string w = file_ + ": " + p.path + ".mesh: " + geometry_.at(p.geometry).file->label + ": usemtl " +
                          quote(name) + " names no material of its mtllib files; those faces use the default material";
    if (warned_.insert(p.geometry + "\n" + name).second) // once per file and name
      scene_.warnings.push_back(w);
  }
}

// The contract: an object is transparent when any of its materials has alpha
// < 1; a map_d (coverage map) makes it transparent too (its texels scale alpha).
// Masked (cut-out) and opaque materials are drawn opaque (alpha_mode).
bool SceneBuilder::is_transparent(const Object& object) const {
  auto see_through = [&](std::size_t i) {
    const Material& m = scene_.materials[i];
    return m.alpha_mode == AlphaMode::blend && (m.alpha < 1.0f || m.maps.d);
  };
  if (object.material_override >= 0)
    return see_through(static_cast<std::size_t>(object.material_override));
  const std::vector<std::uint32_t>& tri = object.mesh->tri_material;
  std::set<std::uint32_t> used(tri.begin(), tri.end());
  return std::any_of(used.begin(), used.end(), [&](std::uint32_t m) { return see_through(m); });
}

} // namespace clr
