#include "scene/material_maps.hpp"

namespace clr {

namespace jr = json_reader;

std::shared_ptr<const TextureImage> TextureCache::get(const std::filesystem::path& file, TextureRole role,
                                                      const std::string& scene_file, const std::string& where) {
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(file, ec);
  const std::string key = (ec ? file : canonical).generic_string();
  auto it = loaded_.find({key, role});
  if (it != loaded_.end())
    return it->second;
  auto image = load_texture(file, role, scene_file, where);
  files_.push_back(file);
  loaded_.emplace(std::pair{key, role}, image);
  return image;
}

TextureFilter parse_texture_filter(const jr::Node& node) {
  return node.choose<TextureFilter>({{"nearest", TextureFilter::nearest},
                                     {"bilinear", TextureFilter::bilinear},
                                     {"trilinear", TextureFilter::trilinear},
                                     {"anisotropic", TextureFilter::anisotropic}});
}

int parse_anisotropy(const jr::Node& node) {
  const long long n = node.integer();
  if (n != 2 && n != 4 && n != 8 && n != 16)
    node.fail(std::to_string(n) + " is not one of 2, 4, 8, 16");
  return int(n);
}

MaterialMaps parse_material_maps(const jr::Object& o, const std::filesystem::path& base_dir, TextureCache& cache) {
  MaterialMaps maps;
  auto map = [&](const char* key, TextureRole role, std::shared_ptr<const TextureImage>& out) {
    const auto node = o.get(key);
    if (!node)
      return;
    const std::string& rel = node->string();
    if (rel.empty())
      node->fail("empty texture path");
    const std::filesystem::path path =
        std::filesystem::path(rel).is_absolute() ? std::filesystem::path(rel) : base_dir / rel;
    out = cache.get(path, role, node->file(), node->path());
  };
  map("map_kd", TextureRole::colour, maps.kd);
  map("map_ks", TextureRole::colour, maps.ks);
  map("map_ke", TextureRole::colour, maps.ke);
  map("map_d", TextureRole::coverage, maps.d);
  if (const auto w = o.get("wrap"))
    maps.wrap = w->choose<TextureWrap>(
        {{"repeat", TextureWrap::repeat}, {"clamp", TextureWrap::clamp}, {"mirror", TextureWrap::mirror}});
  if (const auto f = o.get("texture_filter"))
    maps.filter = parse_texture_filter(*f);
  if (const auto a = o.get("anisotropy"))
    maps.anisotropy = parse_anisotropy(*a);
  return maps;
}

} // namespace clr
