// Scene analysis -> feature plan. Each decision records why it was made.
#include "render/feature_plan.hpp"

#include "clr_shared.h"
#include "render/scene_geometry.hpp"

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

void analyse_shadows(const Scene& scene, FeaturePlan& p) {
  if (!p.lit)
    return; // a geometric AOV: no shadow pass, map or stencil is needed
  p.shadows = plan_shadows(scene, scene_emitters(scene));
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
  p.programs.push_back({"raster.cl", {}, "coverage + 64-bit depth|id keys"});
  // The light-view specialisations, only for the shadow methods present.
  bool light_views = p.shadow_maps || p.planar_shadows || p.shadow_volumes;
  if (p.shadow_maps)
    p.programs.push_back({"vertex.cl", depth_only_defines(), "shadow-map faces: clip position only", "depth-only"});
  if (light_views)
    p.programs.push_back({"setup.cl", depth_only_defines(), "light-view and shadow-geometry triangles", "depth-only"});
  if (p.shadow_maps)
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

void plan_buffers(const Scene& scene, FeaturePlan& p);

void plan_passes_and_buffers(const Scene& scene, FeaturePlan& p) {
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
  plan_buffers(scene, p);
}

// What sizes each buffer, in the words a user changes it with.
constexpr const char* kImageKnob = "image size x samples (image.width/height or --width/--height, render.samples)";
constexpr const char* kMeshKnob = "the triangle and vertex counts of the meshes";

void plan_buffers(const Scene& scene, FeaturePlan& p) {
  const std::uint64_t samples = std::uint64_t(p.sample_width) * p.sample_height;
  const std::uint64_t pixels = std::uint64_t(p.width) * p.height;
  std::uint64_t tris = 0, verts = 0, padded_verts = 0;
  for (const Object& o : scene.objects) {
    tris += o.mesh->triangles.size();
    verts += o.mesh->positions.size();
    padded_verts += (o.mesh->positions.size() + CLR_VERTEX_BLOCK - 1) / CLR_VERTEX_BLOCK * CLR_VERTEX_BLOCK;
  }
  auto add = [&p](std::string name, std::uint64_t bytes, std::string why, std::string knob, bool host = false) {
    p.buffers.push_back({std::move(name), bytes, std::move(why), std::move(knob), host});
  };
  const std::string lights = " x lights with that shadow method (lights[].shadow.method)";
  if (p.shadows.map_texels)
    add("shadow_maps", p.shadows.map_texels * 4, "every shadow-map face, 32-bit depth",
        "shadow-map resolution^2 x faces (lights[].shadow.resolution, area.samples)");
  if (p.shadow_volumes) {
    add("volume_stencil", samples * 4 * std::uint64_t(p.shadow_volumes), "a z-fail count per sample and volume light",
        kImageKnob + lights);
    add("volume_vtx + volume_tris", tris * (24 * 16 + 8 * 16 + 16), "caps and quads, 8 triangles per caster triangle",
        kMeshKnob);
  }
  if (p.planar_shadows) {
    add("planar_mask", samples * 4, "one bit per sample and planar-shadow light", kImageKnob);
    add("planar_vtx + planar_tris", tris * (9 * 16 + 3 * 16), "projected casters, 3 triangles per caster triangle",
        kMeshKnob);
  }
  if (p.transparency == Transparency::weighted)
    add("oit_accum", samples * 5 * 8, "fixed-point sums per sample (c*a*w, a*w, log prod(1-a))", kImageKnob);
  if (p.transparency == Transparency::linked_list) {
    add("oit_heads", samples * 4, "list head per sample", kImageKnob);
    add("oit_nodes", std::uint64_t(p.oit_nodes) * sizeof(clr_OitNode),
        "node pool, first estimate 1 per sample (grown on overflow, capped)",
        std::string(kImageKnob) + ", capped by --oit-memory");
  }
  add("vis (depth|id keys)", samples * 8, "visibility buffer, one 64-bit key per sample", kImageKnob);
  add("color (3 float planes)", samples * 12, "linear colour per sample", kImageKnob);
  add("vtx", verts * 10 * 4, "vertex stage output", kMeshKnob);
  add("setup_tris", std::uint64_t(p.raster_capacity) * sizeof(clr_RasterTri), "raster triangles (grown on overflow)",
      kMeshKnob);
  if (p.runs_vertex_light())
    add("vtx_colors", verts * 2 * 3 * 4 * std::uint64_t(p.color_sets), "Gouraud colour sets per vertex (both sides)",
        std::string(kMeshKnob) + " x shadowed lights");
  if (p.runs_face_light())
    add("tri_colors", tris * 2 * 3 * 4 * std::uint64_t(p.color_sets), "flat colour sets per triangle (both sides)",
        std::string(kMeshKnob) + " x shadowed lights");
  add("bin_tri_ids", std::uint64_t(p.bin_capacity) * 4, "triangle ids per tile (grown on overflow)", kMeshKnob);
  const std::uint64_t geometry = padded_verts * (6 * 4 + 4) + tris * (16 + 4 + 16);
  add("scene geometry", geometry, "positions, normals, indices, materials", kMeshKnob);
  add("output image", pixels * 12, "the image in its pixel format (float RGB at most)",
      "image size (image.width/height or --width/--height)");
  add("scene geometry", geometry, "the arrays uploaded, kept for the next frame", kMeshKnob, true);
  add("image read-back", pixels * 12, "the returned image", "image size (image.width/height or --width/--height)",
      true);
}

// The first capacities of the buffers that grow: the renderer's starting
// point, so the budget counts what is allocated first.
void plan_capacities(const Scene& scene, const PlanOptions& options, FeaturePlan& p) {
  std::uint64_t tris = 0;
  for (const Object& o : scene.objects)
    tris += o.mesh->triangles.size();
  p.raster_capacity = std::uint32_t(std::min<std::uint64_t>(tris + tris / 8 + 1024, 0xFFFFFFF0u));
  p.bin_capacity = std::uint32_t(std::min<std::uint64_t>(2ull * p.raster_capacity + 4096, 0xFFFFFFF0u));
  if (p.transparency == Transparency::linked_list)
    p.oit_nodes = std::uint32_t(std::min<std::uint64_t>(
        {1ull * p.sample_width * p.sample_height + 1024, 0xFFFFFFF0u, options.oit_memory_cap / sizeof(clr_OitNode)}));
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
  static const char* names[] = {"color",    "normal",  "depth",    "albedo", "diffuse",
                                "specular", "ambient", "emission", "shadow", "triangle-id"};
  if (aov.empty())
    return CLR_AOV_COLOR;
  for (int i = 0; i < 10; ++i)
    if (aov == names[i])
      return i;
  throw std::runtime_error("--aov: unknown AOV '" + aov +
                           "' (normal, depth, albedo, diffuse, specular, ambient, emission, shadow, "
                           "triangle-id; see docs/aov.md)");
}

FeaturePlan make_feature_plan(const Scene& scene, const PlanOptions& options) {
  FeaturePlan p;
  p.aov = options.aov;
  p.aov_code = aov_code(options.aov);
  p.blinn = scene.render.reflection == Reflection::blinn_phong;
  p.perspective_correct = scene.render.perspective_correct;
  p.samples = scene.render.samples;
  p.samples_log2 = p.samples == 16 ? 2 : p.samples == 4 ? 1 : 0;
  if (p.aov_code == CLR_AOV_TRIANGLE_ID)
    p.samples_log2 = 0, p.samples = 1; // the id seen through the pixel centre, never averaged
  p.width = std::uint32_t(scene.image.width);
  p.height = std::uint32_t(scene.image.height);
  p.sample_width = p.width << p.samples_log2;
  p.sample_height = p.height << p.samples_log2;
  p.lit = p.aov_code != CLR_AOV_NORMAL && p.aov_code != CLR_AOV_DEPTH && p.aov_code != CLR_AOV_ALBEDO &&
          p.aov_code != CLR_AOV_TRIANGLE_ID;
  if (p.lit)
    analyse_lights(scene, p);
  analyse_objects(scene, p);
  analyse_transparency(scene, p);
  reject_compiled_out(scene, p);
  analyse_shadows(scene, p);
  plan_programs(p);
  plan_capacities(scene, options, p);
  plan_passes_and_buffers(scene, p);
  return p;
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
