#include "render/texture_upload.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace clr {
namespace {

std::uint32_t tiles(int texels) {
  return std::uint32_t((texels + CLR_TEX_TILE - 1) / CLR_TEX_TILE);
}

std::uint64_t level_texels(const TextureImage::Level& l) {
  return std::uint64_t(tiles(l.width)) * tiles(l.height) * CLR_BLOCK;
}

std::uint32_t filter_code(TextureFilter f) {
  switch (f) {
  case TextureFilter::nearest:
    return CLR_FILTER_NEAREST;
  case TextureFilter::bilinear:
    return CLR_FILTER_BILINEAR;
  case TextureFilter::trilinear:
    return CLR_FILTER_TRILINEAR;
  case TextureFilter::anisotropic:
    return CLR_FILTER_ANISOTROPIC;
  }
  return CLR_FILTER_TRILINEAR;
}

std::uint32_t wrap_code(TextureWrap w) {
  return w == TextureWrap::clamp ? CLR_WRAP_CLAMP : w == TextureWrap::mirror ? CLR_WRAP_MIRROR : CLR_WRAP_REPEAT;
}

// RGBA in [0, 1] as 16-bit unsigned normalised channels, r and g in the
// first word, b and a in the second (low half first), rounded to nearest.
void encode_unorm16(const glm::vec4& v, std::uint32_t* dst) {
  std::uint32_t code[4];
  for (int c = 0; c < 4; ++c)
    code[c] = std::uint32_t(std::lround(double(v[c]) * 65535.0));
  dst[0] = code[0] | code[1] << 16;
  dst[1] = code[2] | code[3] << 16;
}

// The materials some object's triangle uses.
std::vector<bool> used_materials(const Scene& scene) {
  std::vector<bool> used(scene.materials.size(), false);
  for (const Object& o : scene.objects) {
    if (o.material_override >= 0) {
      used.at(std::size_t(o.material_override)) = true;
      continue;
    }
    for (std::size_t t = 0; t < o.mesh->triangles.size(); ++t)
      used.at(o.material_of(t)) = true;
  }
  return used;
}

} // namespace

bool scene_has_textures(const Scene& scene) {
  return !scene_textures(scene).empty();
}

std::vector<const TextureImage*> scene_textures(const Scene& scene) {
  std::vector<const TextureImage*> out;
  const std::vector<bool> used = used_materials(scene);
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const MaterialMaps& m = scene.materials[i].maps;
    for (const auto* map : {&m.kd, &m.ks, &m.ke, &m.d})
      if (used[i] && *map && std::find(out.begin(), out.end(), map->get()) == out.end())
        out.push_back(map->get());
  }
  return out;
}

namespace {

// Bit (1 << code(material)) for each drawn material with some map.
template <class Code> std::uint32_t textured_material_mask(const Scene& scene, Code code) {
  std::uint32_t mask = 0;
  const std::vector<bool> used = used_materials(scene);
  for (std::size_t i = 0; i < scene.materials.size(); ++i)
    if (used[i] && scene.materials[i].maps.any())
      mask |= 1u << code(scene.materials[i].maps);
  return mask;
}

} // namespace

std::uint32_t texture_filter_mask(const Scene& scene) {
  return textured_material_mask(
      scene, [&](const MaterialMaps& m) { return filter_code(m.filter.value_or(scene.render.texture_filter)); });
}

std::uint32_t texture_wrap_mask(const Scene& scene) {
  return textured_material_mask(scene, [](const MaterialMaps& m) { return wrap_code(m.wrap); });
}

std::uint64_t texture_texel_count(const Scene& scene) {
  std::uint64_t n = 0;
  for (const TextureImage* t : scene_textures(scene))
    for (const TextureImage::Level& l : t->levels)
      n += level_texels(l);
  return n;
}

clr_MaterialMaps device_material_maps(const MaterialMaps& maps, const Render& render,
                                      const std::vector<const TextureImage*>& textures) {
  clr_MaterialMaps d{};
  const std::shared_ptr<const TextureImage>* m[4] = {&maps.kd, &maps.ks, &maps.ke, &maps.d};
  for (int k = 0; k < 4; ++k) {
    auto it = *m[k] ? std::find(textures.begin(), textures.end(), m[k]->get()) : textures.end();
    d.tex[k] = it == textures.end() ? CLR_NO_TEXTURE : std::uint32_t(it - textures.begin());
  }
  d.wrap = wrap_code(maps.wrap);
  d.filter = filter_code(maps.filter.value_or(render.texture_filter));
  d.anisotropy = std::uint32_t(maps.anisotropy ? maps.anisotropy : render.anisotropy);
  return d;
}

bool texture_texels_are_float(const Scene& scene) {
  for (const TextureImage* t : scene_textures(scene))
    for (const TextureImage::Level& l : t->levels)
      for (const glm::vec4& v : l.texels)
        if (glm::any(glm::lessThan(v, glm::vec4(0.0f))) || glm::any(glm::greaterThan(v, glm::vec4(1.0f))))
          return true;
  return false;
}

TextureArrays build_texture_arrays(const Scene& scene) {
  TextureArrays a;
  const std::vector<const TextureImage*> images = scene_textures(scene);
  const std::uint64_t texels = texture_texel_count(scene);
  if (texels > std::uint64_t(UINT32_MAX) / 4)
    throw std::runtime_error(scene.path + ": textures: " + std::to_string(texels) +
                             " texels with their mip levels, over the renderer's limit of 2^30");
  for (const Material& m : scene.materials)
    a.mat_maps.push_back(device_material_maps(m.maps, scene.render, images));
  a.float_texels = texture_texels_are_float(scene);
  const std::uint32_t words = texture_texel_words(a.float_texels);
  a.texels.assign(std::size_t(texels) * words, 0u);
  std::uint64_t offset = 0;
  for (const TextureImage* t : images) {
    const TextureImage::Level& base = t->levels.front();
    a.textures.push_back(
        {std::uint32_t(a.levels.size()), std::uint32_t(t->levels.size()), float(base.width), float(base.height)});
    for (const TextureImage::Level& l : t->levels) {
      const std::uint32_t tx = tiles(l.width);
      a.levels.push_back({std::uint32_t(offset), std::uint32_t(l.width), std::uint32_t(l.height), tx});
      for (int y = 0; y < l.height; ++y)
        for (int x = 0; x < l.width; ++x) {
          const glm::vec4& v = l.texels[std::size_t(y) * std::size_t(l.width) + std::size_t(x)];
          std::uint32_t* dst =
              a.texels.data() + words * (offset + tiled_texel_index(std::uint32_t(x), std::uint32_t(y), tx));
          if (a.float_texels)
            std::memcpy(dst, &v[0], 4 * sizeof(float));
          else
            encode_unorm16(v, dst);
        }
      offset += level_texels(l);
    }
  }
  return a;
}

} // namespace clr
