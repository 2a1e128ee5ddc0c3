// The texture keys of a material (map_kd, map_ks, map_ke, map_d, wrap,
// texture_filter, anisotropy) and of `render` (texture_filter, anisotropy):
// parsed and their files loaded once per file (docs/scene-format-extensions.md,
// "Textures").
#pragma once

#include "scene/json_reader.hpp"
#include "scene/scene.hpp"
#include "scene/texture_load.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace clr {

// Every texture a scene's loading read, by (file, role): a file several
// materials name is read once.
class TextureCache {
public:
  std::shared_ptr<const TextureImage> get(const std::filesystem::path& file, TextureRole role,
                                          const std::string& scene_file, const std::string& where);
  const std::vector<std::filesystem::path>& files() const { return files_; }

private:
  std::map<std::pair<std::string, TextureRole>, std::shared_ptr<const TextureImage>> loaded_;
  std::vector<std::filesystem::path> files_;
};

// The maps of material object `o` (its keys already checked against the
// material table); relative paths resolve against `base_dir`.
MaterialMaps parse_material_maps(const json_reader::Object& o, const std::filesystem::path& base_dir,
                                 TextureCache& cache);

// `texture_filter` and `anisotropy` (material or render): the names and counts
// docs/scene-format-extensions.md lists.
TextureFilter parse_texture_filter(const json_reader::Node& node);
int parse_anisotropy(const json_reader::Node& node);

} // namespace clr
