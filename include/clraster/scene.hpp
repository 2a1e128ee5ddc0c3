// clraster's in-memory scene: what a clraster-scene/1 file
// (docs/scene-format.md) says, after validation, meshes loaded and normals
// computed; or what a program builds itself (the renderer checks every index
// before it uploads anything). Public: plain structs over the standard library
// and GLM only. Positions and transforms are double where precision matters
// (huge coordinates, camera-relative view transforms); per-vertex data is float.
#pragma once

#include "clraster/animation.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace clr {

struct Image {
  int width = 0, height = 0;
  glm::vec3 background{0.0f};
};

enum class Projection { perspective, orthographic };

struct Camera {
  glm::dvec3 eye{0, 0, 5}, target{0, 0, 0}, up{0, 1, 0};
  Projection projection = Projection::perspective;
  double fov_y_deg = 45;   // perspective: full vertical field of view
  double ortho_height = 2; // orthographic: view height in world units
  double near = 0.1, far = 100;
};

enum class TextureFilter { nearest, bilinear, trilinear, anisotropic };
enum class TextureWrap { repeat, clamp, mirror };

// A texture as loaded: its mip pyramid in linear RGBA float (level 0 the
// file's image, each next level a 2x2 box filter of the one before, sizes
// halved and rounded down, at least 1), rows top to bottom as in the file.
struct TextureImage {
  struct Level {
    int width = 0, height = 0;
    std::vector<glm::vec4> texels; // width * height, row-major
  };
  std::string source; // the file, for messages
  std::vector<Level> levels;
};

// The texture maps of a material; each multiplies its coefficient per sample
// (map_d multiplies alpha with the image's first channel).
struct MaterialMaps {
  std::shared_ptr<const TextureImage> kd, ks, ke, d;
  TextureWrap wrap = TextureWrap::repeat;
  std::optional<TextureFilter> filter; // unset: render.texture_filter
  int anisotropy = 0;                  // probes of anisotropic filtering; 0: render.anisotropy
  bool any() const { return kd || ks || ke || d; }
};

// How a material's alpha (alpha * map_d) is used: blend (the contract: alpha
// < 1 or a map_d makes the object transparent), opaque (alpha and map_d
// ignored), mask (a cut-out, drawn opaque: samples with alpha * map_d <
// alpha_cutoff are discarded; docs/scene-format-extensions.md).
enum class AlphaMode { blend, opaque, mask };

struct Material {
  std::string name;
  glm::vec3 ka{0.8f}, kd{0.8f}, ks{0.0f}, ke{0.0f};
  float ns = 32.0f;
  float alpha = 1.0f;
  AlphaMode alpha_mode = AlphaMode::blend;
  float alpha_cutoff = 0.5f; // mask: in (0, 1]
  MaterialMaps maps;
  bool masked() const { return alpha_mode == AlphaMode::mask; }
};

enum class LightType { ambient, point, directional, spot };
enum class ShadowMethod { none, map, volume, planar };

struct Shadow {
  ShadowMethod method = ShadowMethod::none;
  int resolution = 2048;        // map: texels per side (per cube face for point lights)
  std::optional<double> bias;   // map: world units along the ray to the light; unset = renderer default
  int pcf = 1;                  // map: PCF kernel width in texels (1 = hard)
  glm::dvec4 plane{0, 1, 0, 0}; // planar: a*x + b*y + c*z + d = 0, normalised so |(a, b, c)| = 1
};

struct AreaLight {
  glm::dvec2 size{0, 0}; // w x h rectangle facing the light's direction
  int samples = 1;       // point samples over it
};

struct Light {
  LightType type = LightType::point;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  glm::dvec3 position{0, 0, 0};
  glm::dvec3 direction{0, -1, 0};  // directional/spot: the direction light travels in (unit length)
  double cutoff_deg = 90;          // spot half-angle, (0, 90]
  double exponent = 0;             // spot fall-off exponent, >= 0
  glm::dvec3 attenuation{0, 0, 1}; // [kc, kl, kq]
  Shadow shadow;
  std::optional<AreaLight> area;
  glm::vec3 rgb_intensity() const { return color * intensity; }
  // cos(cutoff), exactly 0 for the 90-degree half-space cone (std::cos gives
  // 6e-17 there, which would put points exactly at 90 degrees outside it).
  double cos_cutoff() const { return cutoff_deg == 90.0 ? 0.0 : std::cos(cutoff_deg * 3.14159265358979323846 / 180.0); }
};

enum class Shading { flat, gouraud, phong };
enum class NormalSource { file_or_area, mesh, average, area, angle };
enum class Cull { back, none };

// A triangle mesh in object space. Vertices are the unique corners the
// renderer needs: one per OBJ position when normals are computed (normals are
// per position index, as the contract says), one per (position, normal) pair
// when the file's normals are used.
struct Mesh {
  std::string source;                      // file path or "primitive:sphere" (messages)
  std::vector<glm::vec3> positions;        // per vertex
  std::vector<glm::vec3> normals;          // per vertex, unit length or zero (zero: use face normal)
  std::vector<glm::uvec3> triangles;       // vertex indices, counter-clockwise = front
  std::vector<std::uint32_t> tri_material; // per triangle: index into Scene::materials
  // Per vertex texture coordinates (u right, v up: v = 0 is the image's
  // bottom row, as OBJ and the contract have it), or empty.
  std::vector<glm::vec2> uvs;
};

struct Object {
  std::shared_ptr<const Mesh> mesh;
  glm::dmat4 model{1.0}; // object -> world
  Shading shading = Shading::phong;
  Cull cull = Cull::back;
  bool casts_shadows = true;
  bool transparent = false; // any of its materials has alpha < 1
  // Scene-level `material` of the object: overrides the mesh's (MTL) per-triangle
  // materials. Meshes are shared between objects, so the override lives here.
  std::int32_t material_override = -1; // index into Scene::materials, -1: none
  std::uint32_t material_of(std::size_t tri) const {
    if (material_override >= 0)
      return std::uint32_t(material_override);
    return mesh->tri_material.empty() ? 0 : mesh->tri_material[tri];
  }
};

enum class Reflection { phong, blinn_phong };
enum class Transparency { linked_list, sorted, weighted, none };

struct Render {
  Reflection reflection = Reflection::phong;
  Transparency transparency = Transparency::linked_list;
  int max_layers = 16;
  int samples = 1; // 1, 4 or 16
  bool perspective_correct = true;
  TextureFilter texture_filter = TextureFilter::trilinear;
  int anisotropy = 16; // probes of anisotropic filtering: 2, 4, 8 or 16
};

struct Scene {
  std::string path; // the scene file, for messages
  Image image;
  Camera camera;
  std::vector<Material> materials; // named scene materials, then MTL materials, then the default
  std::vector<Light> lights;
  std::vector<Object> objects;
  Render render;
  std::optional<Animation> animation;              // the scene's `animation` section and keys, if any
  std::vector<std::string> warnings;               // non-fatal findings of loading, one line each (the CLI prints them)
  std::vector<std::filesystem::path> source_files; // every file loading read (scene, meshes, MTL): never an output
};

} // namespace clr
