// Scene analysis -> feature plan. Each decision records why it was made.
#include "render/feature_plan.hpp"

#include "clr_shared.h"
#include "render/aov.hpp"
#include "render/buffer_sizes.hpp"
#include "render/capacity_policy.hpp"
#include "render/scene_geometry.hpp"
#include "render/texture_upload.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace clr {
namespace {

void analyse_lights(const Scene& scene, FeaturePlan& p) {
  for (const Light& l : scene.lights) {
    p.point |= l.type == LightType::point;
    p.spot |= l.type == LightType::spot;
    p.directional |= l.type == LightType::directional;
    bool attenuated = l.type == LightType::point || l.type == LightType::spot;
    p.attenuation |= attenuated && l.attenuation != glm::dvec3(0, 0, 1);
  }
}

void analyse_objects(const Scene& scene, FeaturePlan& p) {
  for (const Object& o : scene.objects) {
    p.phong |= o.shading == Shading::phong;
    p.gouraud |= o.shading == Shading::gouraud;
    p.flat |= o.shading == Shading::flat;
    for (std::size_t t = 0; t < o.mesh->triangles.size() && !p.specular; ++t)
      p.specular |= scene.materials[o.material_of(t)].ks != glm::vec3(0.0f);
  }
  bool any_light = p.point || p.spot || p.directional;
  p.specular &= any_light;
}

// A Gouraud or flat object whose material has a colour map: its colour sets
// are stored in two parts (CLR_COLOR_PARTS=2) that the maps multiply per sample.
void analyse_interpolated_maps(const Scene& scene, FeaturePlan& p) {
  if (!p.textures || !p.lit)
    return;
  for (const Object& o : scene.objects) {
    if (o.shading == Shading::phong)
      continue;
    for (std::size_t t = 0; t < o.mesh->triangles.size(); ++t) {
      const MaterialMaps& m = scene.materials[o.material_of(t)].maps;
      if (m.kd || m.ks || m.ke) {
        p.color_parts = 2;
        return;
      }
      if (o.material_override >= 0)
        break; // one material for every triangle
    }
  }
}

std::vector<std::string> lighting_defines(const FeaturePlan& p) {
  std::vector<std::string> d;
  if (p.point)
    d.push_back("CLR_HAS_POINT");
  if (p.spot)
    d.push_back("CLR_HAS_SPOT");
  if (p.directional)
    d.push_back("CLR_HAS_DIRECTIONAL");
  if (p.specular)
    d.push_back("CLR_HAS_SPECULAR");
  if (p.attenuation)
    d.push_back("CLR_HAS_ATTENUATION");
  if (p.specular && p.blinn)
    d.push_back("CLR_BLINN");
  return d;
}

void analyse_transparency(const Scene& scene, FeaturePlan& p) {
  bool any = false;
  for (const Object& o : scene.objects)
    any |= o.transparent;
  p.transparency = any && p.aov_code == CLR_AOV_COLOR ? scene.render.transparency : Transparency::none;
  p.max_layers = scene.render.max_layers;
}

// Cut-outs (alpha_mode mask): the alpha test runs in the rasterizer, for the
// colour image and every AOV (their holes show what lies behind). Transparent
// objects are not drawn in the opaque pass of the colour image, so there only
// opaque objects' masks count; an AOV draws every object in that pass.
bool object_masked(const Scene& scene, const Object& o, bool every_object) {
  if (o.transparent && !every_object)
    return false;
  if (o.material_override >= 0)
    return scene.materials[std::size_t(o.material_override)].masked();
  return std::any_of(o.mesh->tri_material.begin(), o.mesh->tri_material.end(),
                     [&](std::uint32_t m) { return scene.materials[m].masked(); });
}

void analyse_alpha_mask(const Scene& scene, FeaturePlan& p) {
  for (const Object& o : scene.objects)
    if (object_masked(scene, o, p.aov_code != CLR_AOV_COLOR)) {
      p.alpha_mask = true;
      p.shadow_alpha_mask |= o.casts_shadows && p.shadow_maps;
    }
}

// The texture buffers exist where the shading samples maps or a cut-out's
// alpha test reads map_d (in every AOV: the normal AOV of a cut-out shows
// its holes).
void analyse_texture_buffers(const Scene& scene, FeaturePlan& p) {
  p.texture_buffers = p.textures || (p.alpha_mask && scene_has_textures(scene));
  if (!p.texture_buffers)
    return;
  p.texture_texels = texture_texel_count(scene);
  p.texture_float = texture_texels_are_float(scene);
  p.texture_filters = texture_filter_mask(scene);
  p.texture_wraps = texture_wrap_mask(scene);
}

// The texture code a program needs: the texel format, and only the filters
// and wrap modes some textured material uses (texture_sample.clh).
void append_texture_defines(const FeaturePlan& p, std::vector<std::string>& d) {
  d.push_back("CLR_HAS_TEXTURES");
  if (p.texture_float)
    d.push_back("CLR_TEX_FLOAT");
  d.push_back("CLR_TEX_FILTERS=" + std::to_string(p.texture_filters));
  d.push_back("CLR_TEX_WRAPS=" + std::to_string(p.texture_wraps));
}

// `camera`: the camera's texture coordinates follow the shading's
// interpolation mode; a light view's are perspective-correct.
std::vector<std::string> alpha_mask_defines(const FeaturePlan& p, bool camera) {
  std::vector<std::string> d = {"CLR_ALPHA_MASK"};
  if (p.texture_buffers) // masks sample map_d
    append_texture_defines(p, d);
  if (camera && !p.perspective_correct)
    d.push_back("CLR_SCREEN_LINEAR");
  return d;
}

void analyse_shadows(const Scene& scene, FeaturePlan& p) {
  if (!p.lit)
    return; // a geometric AOV: no shadow pass, map or stencil is needed
  p.shadows = plan_shadows(scene, scene_emitters(scene), p.tile_h_log2);
  p.shadow_slots = int(p.shadows.slots.size());
  for (const ShadowSlot& s : p.shadows.slots) {
    p.shadow_maps |= s.method == ShadowMethod::map;
    p.shadow_volumes += s.method == ShadowMethod::volume;
    p.planar_shadows += s.method == ShadowMethod::planar;
  }
  p.color_sets = 1 + p.shadow_slots;
}

std::vector<std::string> shading_defines(const FeaturePlan& p) {
  std::vector<std::string> d;
  if (p.shadow_slots) {
    d.push_back("CLR_HAS_SHADOWS");
    d.push_back("CLR_SHADOW_SLOTS=" + std::to_string(p.shadow_slots));
  }
  if (p.shadow_maps)
    d.push_back("CLR_HAS_SHADOW_MAP");
  if (p.planar_shadows)
    d.push_back("CLR_HAS_PLANAR_SHADOW");
  if (p.shadow_volumes)
    d.push_back("CLR_HAS_SHADOW_VOLUME");
  if (p.aov_code != CLR_AOV_COLOR)
    d.push_back("CLR_AOV=" + std::to_string(p.aov_code));
  if (!p.perspective_correct)
    d.push_back("CLR_SCREEN_LINEAR");
  if (p.textures) // before the return: the albedo AOV samples map_kd
    append_texture_defines(p, d);
  if (!p.lit)
    return d; // geometric AOVs read no shading model's code
  if (p.phong)
    d.push_back("CLR_HAS_PHONG");
  if (p.gouraud)
    d.push_back("CLR_HAS_GOURAUD");
  if (p.flat)
    d.push_back("CLR_HAS_FLAT");
  // Colour sets are stored only by vertex_light / face_light.
  if (p.color_sets != 1 && (p.gouraud || p.flat))
    d.push_back("CLR_COLOR_SETS=" + std::to_string(p.color_sets));
  if (p.color_parts != 1)
    d.push_back("CLR_COLOR_PARTS=" + std::to_string(p.color_parts));
  return d;
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

void plan_programs(FeaturePlan& p) {
  auto light = lighting_defines(p);
  auto shade = shading_defines(p);
  p.programs.push_back({"clear.cl", {}, "targets and counters reset every frame"});
  // vertex_transform reads no feature define; only vertex_light / face_light do.
  bool per_vertex_or_face = p.runs_vertex_light() || p.runs_face_light();
  p.programs.push_back({"vertex.cl", per_vertex_or_face ? concat(light, shade) : std::vector<std::string>{},
                        per_vertex_or_face ? "vertex transform; per-vertex/per-face lighting"
                                           : "vertex transform (no per-vertex/per-face lighting)"});
  p.programs.push_back({"setup.cl", {}, "cull, clip, snap to 64-bit edge functions"});
  p.programs.push_back({"bin.cl", {}, "triangles into 16-pixel tiles"});
  if (p.alpha_mask)
    p.programs.push_back(
        {"raster.cl", alpha_mask_defines(p, true), "coverage + 64-bit depth|id keys; alpha test of cut-outs"});
  else
    p.programs.push_back({"raster.cl", {}, "coverage + 64-bit depth|id keys"});
  // The light-view specialisations, only for the shadow methods present.
  bool light_views = p.shadow_maps || p.planar_shadows || p.shadow_volumes;
  if (p.shadow_maps)
    p.programs.push_back({"vertex.cl", depth_only_defines(), "shadow-map faces: clip position only", "depth-only"});
  if (light_views)
    p.programs.push_back({"setup.cl", depth_only_defines(), "light-view and shadow-geometry triangles", "depth-only"});
  if (p.shadow_alpha_mask)
    p.programs.push_back({"raster.cl", concat(depth_only_defines(), alpha_mask_defines(p, false)),
                          "32-bit depth per shadow-map texel; alpha test of cut-out casters", "depth-only"});
  else if (p.shadow_maps)
    p.programs.push_back({"raster.cl", depth_only_defines(), "32-bit depth per shadow-map texel", "depth-only"});
  if (p.planar_shadows) {
    p.programs.push_back({"shadow_planar.cl", {}, "casters projected onto the receiver plane"});
    p.programs.push_back({"raster.cl", {"CLR_RASTER_MASK"}, "one bit per sample and planar light", "mask"});
  }
  if (p.shadow_volumes) {
    p.programs.push_back({"shadow_volume.cl", {}, "silhouette quads and caps per caster triangle"});
    p.programs.push_back({"raster.cl", {"CLR_RASTER_STENCIL"}, "z-fail count per sample", "stencil"});
  }
  p.programs.push_back({"shade.cl", concat(light, shade), "the shading equation for the lights and models present"});
  p.programs.push_back({"output.cl", {}, "box filter + pixel format"});
  std::vector<std::string> oit_defines = concat(concat(light, shade), {"CLR_HAS_TRANSPARENCY"});
  if (p.transparency == Transparency::sorted)
    p.programs.push_back({"oit_sorted.cl", oit_defines, "per-tile back-to-front sort and ordered blend"});
  if (p.transparency == Transparency::weighted)
    p.programs.push_back({"oit_weighted.cl", oit_defines, "weighted blended OIT: accumulate and composite"});
  if (p.transparency == Transparency::linked_list) {
    p.programs.push_back({"oit_insert.cl", concat(concat(light, shade), {"CLR_HAS_TRANSPARENCY"}),
                          "transparent fragments shaded into per-pixel lists"});
    p.programs.push_back({"resolve.cl",
                          {"CLR_MAX_LAYERS=" + std::to_string(p.max_layers)},
                          "sort the nearest max_layers per sample and blend"});
  }
}

void plan_passes(const Scene& scene, FeaturePlan& p) {
  for (const ShadowSlot& s : p.shadows.slots) {
    std::string light = "light " + std::to_string(s.emitter.scene_light) +
                        (s.emitter.sample || scene.lights[std::size_t(s.emitter.scene_light)].area
                             ? " sample " + std::to_string(s.emitter.sample)
                             : "");
    if (s.method == ShadowMethod::volume)
      p.passes.push_back({"shadow volume for " + light + " (extrude, setup, bin, z-fail stencil raster)",
                          "shadow.method volume; per frame, after the camera's raster"});
    if (s.method == ShadowMethod::planar)
      p.passes.push_back({"planar shadow for " + light + " on " + std::to_string(s.receivers.size()) +
                              " receiver object(s) (project, setup, bin, mask raster)",
                          "shadow.method planar; per frame, after the camera's vertex stage"});
    if (s.method == ShadowMethod::map) {
      std::string what = std::to_string(s.faces.size()) + " x " + std::to_string(s.resolution) + "^2";
      p.passes.push_back({"shadow map " + what + " for " + light + " (depth-only vertex, setup, bin, raster)",
                          "shadow.method map; built once, reused while the scene is unchanged"});
    }
  }
  p.passes.push_back({"camera view: vertex, setup, bin, raster", "every scene"});
  if (p.runs_vertex_light())
    p.passes.push_back({"vertex_light", "Gouraud objects present"});
  if (p.runs_face_light())
    p.passes.push_back({"face_light", "flat objects present"});
  if (p.transparency == Transparency::linked_list)
    p.passes.push_back({"transparent view: setup, bin, insert into per-pixel lists",
                        "objects with alpha < 1, transparency.method linked-list"});
  if (p.transparency == Transparency::sorted)
    p.passes.push_back({"transparent view: setup, bin, per-tile sort; blend after shading",
                        "objects with alpha < 1, transparency.method sorted"});
  if (p.transparency == Transparency::weighted)
    p.passes.push_back({"transparent view: setup, bin, weighted accumulate; composite after shading",
                        "objects with alpha < 1, transparency.method weighted"});
  p.passes.push_back({"shade", "colour of every visible sample"});
  if (p.transparency == Transparency::linked_list)
    p.passes.push_back(
        {"resolve (max_layers " + std::to_string(p.max_layers) + ")", "blend the sorted lists over the opaque colour"});
  p.passes.push_back({p.samples > 1 ? "output (box filter " + std::to_string(p.samples) + " samples)" : "output",
                      "image format conversion on the device"});
}

// What sizes each buffer, in the words a user changes it with.
constexpr const char* kImageKnob = "image size x samples (image.width/height or --width/--height, render.samples)";
constexpr const char* kMeshKnob = "the triangle and vertex counts of the meshes";
constexpr const char* kPixelKnob = "image size (image.width/height or --width/--height)";

template <class T>
void add_buffer(FeaturePlan& p, const char* name, std::size_t count, const char* why, std::string knob) {
  p.buffers.push_back({name, DeviceBuffer<T>::allocation_bytes(count), why, std::move(knob)});
}

// The larger buffers, at the sizes the renderer allocates for the first
// frame (render/buffer_sizes.hpp; the device-sized ones grow on overflow),
// then the scene arrays and the image as the memory budget counts them.
void plan_buffers(const Scene& scene, FeaturePlan& p, const GeometryLayout& layout, const FrameCapacities& caps) {
  FrameBufferSizes n = frame_buffer_sizes(p, layout, caps);
  const std::string per_light = " x lights with that shadow method (lights[].shadow.method)";
  if (n.shadow_maps)
    add_buffer<std::uint32_t>(p, "shadow_maps", n.shadow_maps, "every shadow-map face, 32-bit depth",
                              "shadow-map resolution^2 x faces (lights[].shadow.resolution, area.samples)");
  if (p.shadow_volumes) {
    ShadowGeometrySizes g = shadow_geometry_sizes(layout.tri_count, CLR_VOLUME_TRIS);
    add_buffer<std::int32_t>(p, "volume_stencil", n.volume_stencil, "a z-fail count per sample and volume light",
                             kImageKnob + per_light);
    add_buffer<float>(p, "volume_vtx", g.vtx_floats, "caps and side quads, 8 triangles per caster triangle", kMeshKnob);
    add_buffer<cl_uint4>(p, "volume_tris", g.tris, "their vertex indices", kMeshKnob);
    add_buffer<cl_int4>(p, "volume_adjacency", layout.tri_count, "the neighbour across each edge (silhouettes)",
                        kMeshKnob);
  }
  if (p.planar_shadows) {
    ShadowGeometrySizes g = shadow_geometry_sizes(layout.tri_count, CLR_PLANAR_TRIS);
    add_buffer<std::uint32_t>(p, "planar_mask", n.planar_mask, "one bit per sample and planar-shadow light",
                              kImageKnob);
    add_buffer<float>(p, "planar_vtx", g.vtx_floats, "projected casters, 3 triangles per caster triangle", kMeshKnob);
    add_buffer<cl_uint4>(p, "planar_tris", g.tris, "their vertex indices", kMeshKnob);
  }
  if (n.oit_accum)
    add_buffer<cl_long>(p, "oit_accum", n.oit_accum, "fixed-point sums per sample (c*a*w, a*w, log prod(1-a))",
                        kImageKnob);
  if (n.oit_heads) {
    add_buffer<std::uint32_t>(p, "oit_heads", n.oit_heads, "list head per sample", kImageKnob);
    add_buffer<clr_OitNode>(p, "oit_nodes", n.oit_nodes,
                            "node pool, first estimate 1 per sample (grown on overflow, capped)",
                            std::string(kImageKnob) + ", capped by --oit-memory");
  }
  add_buffer<cl_ulong>(p, "vis", n.vis, "visibility buffer, one 64-bit depth|id key per sample", kImageKnob);
  add_buffer<float>(p, "color", n.color, "linear colour per sample, 3 float planes", kImageKnob);
  add_buffer<float>(p, "vtx", n.vtx, "vertex stage output, CLR_VTX_FLOATS per vertex", kMeshKnob);
  add_buffer<clr_RasterTri>(p, "setup_tris", n.setup_tris, "raster triangles (grown on overflow)", kMeshKnob);
  add_buffer<std::uint32_t>(p, "bin_tri_ids", n.bin_tri_ids, "the tiles' triangle lists (grown on overflow)",
                            kMeshKnob);
  if (p.texture_buffers)
    add_buffer<std::uint32_t>(p, "tex_texels", std::size_t(p.texture_texels) * texture_texel_words(p.texture_float),
                              p.texture_float
                                  ? "the textures' mip pyramids, linear RGBA float in 4x4-texel tiles"
                                  : "the textures' mip pyramids, linear RGBA 16-bit unorm in 4x4-texel tiles",
                              "the texture files' sizes (materials' map_kd, map_ks, map_ke, map_d)");
  const bool parts = p.color_parts == 2; // diffuse and specular apart, for a textured object's maps
  if (n.vtx_colors)
    add_buffer<float>(p, "vtx_colors", n.vtx_colors,
                      parts ? "Gouraud colour sets per vertex (both sides), diffuse and specular parts"
                            : "Gouraud colour sets per vertex (both sides)",
                      std::string(kMeshKnob) + " x shadowed lights");
  if (n.tri_colors)
    add_buffer<float>(p, "tri_colors", n.tri_colors,
                      parts ? "flat colour sets per triangle (both sides), diffuse and specular parts"
                            : "flat colour sets per triangle (both sides)",
                      std::string(kMeshKnob) + " x shadowed lights");
  // Counted for the budget, not allocated under these names: the scene's
  // arrays (several buffers, mesh_pos to materials) and the image at its
  // widest format; each also kept on the host.
  std::uint64_t padded_verts = 0;
  for (const Object& o : scene.objects)
    padded_verts += (o.mesh->positions.size() + CLR_VERTEX_BLOCK - 1) / CLR_VERTEX_BLOCK * CLR_VERTEX_BLOCK;
  const std::uint64_t geometry = std::max<std::uint64_t>(padded_verts, layout.vertex_stride) * (6 * 4 + 4) +
                                 std::uint64_t(layout.tri_stride) * (sizeof(cl_uint4) + 4 + sizeof(cl_float4));
  const std::uint64_t image = std::uint64_t(n.output) * sizeof(float);
  if (p.texture_buffers) {
    // The pyramids stay with the scene on the host; the texel array is built
    // beside them once, for the upload.
    std::uint64_t pyramids = 0;
    for (const TextureImage* t : scene_textures(scene))
      for (const TextureImage::Level& l : t->levels)
        pyramids += std::uint64_t(l.width) * std::uint64_t(l.height) * sizeof(glm::vec4);
    add_buffer<float>(p, "vtx_uvs", std::size_t(layout.vertex_stride) * 2, "texture coordinates, 2 float arrays",
                      kMeshKnob);
    p.buffers.push_back(
        {"texture pyramids", pyramids, "the loaded textures and their mip levels", "the texture files' sizes", true});
  }
  p.buffers.push_back({kPlannedSceneGeometry, geometry, "positions, normals, indices, materials", kMeshKnob});
  p.buffers.push_back({kPlannedOutputImage, image, "the image in its pixel format (float RGB at most)", kPixelKnob});
  p.buffers.push_back(
      {kPlannedSceneGeometry, geometry, "the arrays uploaded, kept for the next frame", kMeshKnob, true});
  p.buffers.push_back({"image read-back", image, "the returned image", kPixelKnob, true});
}

// Features compiled out of this build (CMake options): a clear error, never a
// silently different image.
void reject_compiled_out(const Scene& scene, const FeaturePlan& p) {
  auto compiled_out = [&](const std::string& what, const char* option) {
    throw std::runtime_error(scene.path + ": " + what + " needs a build with " + option + "=ON");
  };
  if (!CLR_WITH_SHADOWS)
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
      if (scene.lights[i].shadow.method != ShadowMethod::none)
        compiled_out("lights[" + std::to_string(i) + "].shadow", "CLRASTER_WITH_SHADOWS");
  if (!CLR_WITH_TRANSPARENCY && p.transparency != Transparency::none)
    compiled_out("transparency (objects with alpha < 1)", "CLRASTER_WITH_TRANSPARENCY");
}

} // namespace

const PlannedProgram& FeaturePlan::program(const std::string& file, const std::string& variant) const {
  for (const PlannedProgram& prog : programs)
    if (prog.file == file && prog.variant == variant)
      return prog;
  throw std::logic_error("feature plan has no program " + file + (variant.empty() ? "" : " (" + variant + ")"));
}

int aov_code(const std::string& aov) {
  if (aov.empty())
    return CLR_AOV_COLOR;
  if (std::optional<Aov> known = parse_aov(aov))
    return int(*known);
  throw std::runtime_error("--aov: unknown AOV '" + aov + "' (" + aov_name_list() + "; see docs/aov.md)");
}

std::uint32_t tile_height_log2(std::uint32_t tile_height) {
  if (tile_height != 8 && tile_height != 16)
    throw std::runtime_error("tile height must be 8 or 16 (got " + std::to_string(tile_height) + ")");
  return tile_height == 8 ? 3 : 4;
}

std::vector<std::string> tile_height_defines(std::uint32_t tile_height) {
  std::uint32_t log2 = tile_height_log2(tile_height);
  if (log2 == 4) // clr_shared.h's default
    return {};
  return {"CLR_TILE_H_LOG2=" + std::to_string(log2)};
}

std::uint32_t kernel_lanes(std::uint32_t requested) {
  // 0: 16 on every CPU measured, AVX2 (native 8 floats) included, where 8
  // lanes took 0.93-1.26x the time of 16 (about 1.2x at the median), the
  // shading most (docs/performance.md, "Lane width and tile shape",
  // bench/kernel_shape.py).
  if (requested == 0)
    return 16;
  if (requested != 8 && requested != 16)
    throw std::runtime_error("lanes must be 8 or 16 (got " + std::to_string(requested) + ")");
  return requested;
}

FeaturePlan make_feature_plan(const Scene& scene, const PlanOptions& options, const GeometryLayout& layout) {
  FeaturePlan p;
  p.aov = options.aov;
  p.aov_code = aov_code(options.aov);
  p.blinn = scene.render.reflection == Reflection::blinn_phong;
  p.perspective_correct = scene.render.perspective_correct;
  // Every AOV the maps change (the colour, its terms, the albedo) samples them.
  p.textures = scene_has_textures(scene) && p.aov_code != CLR_AOV_NORMAL && p.aov_code != CLR_AOV_DEPTH &&
               p.aov_code != CLR_AOV_SHADOW && p.aov_code != CLR_AOV_TRIANGLE_ID;
  p.samples = scene.render.samples;
  p.samples_log2 = p.samples == 16 ? 2 : p.samples == 4 ? 1 : 0;
  if (p.aov_code == CLR_AOV_TRIANGLE_ID)
    p.samples_log2 = 0, p.samples = 1; // the id seen through the pixel centre, never averaged
  p.width = std::uint32_t(scene.image.width);
  p.height = std::uint32_t(scene.image.height);
  p.sample_width = p.width << p.samples_log2;
  p.sample_height = p.height << p.samples_log2;
  p.tile_h_log2 = tile_height_log2(options.tile_height);
  p.lit = p.aov_code != CLR_AOV_NORMAL && p.aov_code != CLR_AOV_DEPTH && p.aov_code != CLR_AOV_ALBEDO &&
          p.aov_code != CLR_AOV_TRIANGLE_ID;
  if (p.lit)
    analyse_lights(scene, p);
  analyse_objects(scene, p);
  analyse_interpolated_maps(scene, p);
  analyse_transparency(scene, p);
  reject_compiled_out(scene, p);
  analyse_shadows(scene, p);
  analyse_alpha_mask(scene, p);
  analyse_texture_buffers(scene, p);
  plan_programs(p);
  plan_passes(scene, p);
  CapacityPolicy policy(options.oit_memory_cap, p.transparency == Transparency::linked_list);
  plan_buffers(scene, p, layout, policy.first(layout.tri_count, frame_buffer_sizes(p, layout, {}).samples));
  return p;
}

FeaturePlan make_feature_plan(const Scene& scene, const PlanOptions& options) {
  return make_feature_plan(scene, options, geometry_layout(scene));
}

std::string FeaturePlan::describe() const {
  std::ostringstream s;
  s << "passes:\n";
  for (const PlannedPass& pass : passes)
    s << "  " << pass.name << "  (" << pass.why << ")\n";
  auto list = [&](bool host) {
    for (const PlannedBuffer& b : buffers)
      if (b.host == host)
        s << "  " << b.name << "  " << (b.bytes + 1023) / 1024 << " KiB  (" << b.why << ")\n";
  };
  s << "buffers:\n";
  list(false);
  s << "kernel programs:\n";
  for (const PlannedProgram& prog : programs) {
    s << "  " << prog.file;
    if (!prog.variant.empty())
      s << " [" << prog.variant << "]";
    for (const std::string& d : prog.defines)
      s << " -D" << d;
    s << "  (" << prog.why << ")\n";
  }
  // Last, so that the buffer section stays the device's (bench/ sums it).
  s << "host copies:\n";
  list(true);
  s << "memory: " << format_bytes(total_bytes(buffers))
    << " planned, host and device (the budget, docs/reliability.md)\n";
  return s.str();
}

} // namespace clr
