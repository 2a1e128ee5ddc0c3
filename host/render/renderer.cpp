// The renderer: runs the planned passes of a frame in order on one in-order
// queue, reads back once (counters + image), and re-renders when a buffer
// overflowed (setup_tris, bin_tri_ids) after growing it, CudaRaster-style.
#include "clraster/clraster.hpp"

#include "cl/device.hpp"
#include "passes/bin_pass.hpp"
#include "passes/clear_pass.hpp"
#if CLR_WITH_TRANSPARENCY
#include "passes/oit_pass.hpp"
#endif
#include "passes/output_pass.hpp"
#include "passes/raster_pass.hpp"
#include "passes/setup_pass.hpp"
#include "passes/shade_pass.hpp"
#if CLR_WITH_SHADOWS
#include "passes/shadow_planar_pass.hpp"
#include "passes/shadow_volume_pass.hpp"
#include "render/volume_adjacency.hpp"
#endif
#include "passes/vertex_pass.hpp"
#include "render/feature_plan.hpp"
#include "render/frame_buffers.hpp"
#include "render/memory_budget.hpp"
#include "render/scene_geometry.hpp"
#include "render/view_setup.hpp"
#include "scene/scene_indices.hpp"

#include <chrono>
#include <cstring>
#include <new>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace clr {
namespace {

constexpr int kMaxRetries = 6;

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<cl_uint4> to_uint4(const std::vector<std::array<std::uint32_t, 4>>& tris) {
  std::vector<cl_uint4> out(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (int k = 0; k < 4; ++k)
      out[i].s[k] = tris[i][k];
  return out;
}

// The passes of the camera view, created from the plan (only what it needs).
struct CameraPasses {
  CameraPasses(ProgramCache& cache, const FeaturePlan& plan)
      : clear(cache), vertex(cache, plan, false), setup(cache, plan, false), bin(cache),
        raster(cache, RasterMode::visibility), shade(cache, plan), output(cache) {}
  ClearPass clear;
  VertexPass vertex;
  SetupPass setup;
  BinPass bin;
  RasterPass raster;
  ShadePass shade;
  OutputPass output;
};

// The depth-only specialisation of the same stages, for shadow-map faces.
struct DepthPasses {
  DepthPasses(ProgramCache& cache, const FeaturePlan& plan)
      : vertex(cache, plan, true), setup(cache, plan, true), raster(cache, RasterMode::depth_only) {}
  VertexPass vertex;
  SetupPass setup;
  RasterPass raster;
};

std::string shadow_stage_name(const Scene& scene, const ShadowSlot& s) {
  std::string name = "shadow map: light " + std::to_string(s.emitter.scene_light);
  if (scene.lights[std::size_t(s.emitter.scene_light)].area)
    name += " (area samples)";
  return name;
}

} // namespace

struct Renderer::Impl {
  explicit Impl(const RenderOptions& o)
      : options(o), device(o.device), cache(device, !o.disk_cache         ? std::filesystem::path()
                                                    : o.cache_dir.empty() ? ProgramCache::default_disk_dir()
                                                                          : o.cache_dir) {}

  RenderOptions options;
  ClDevice device;
  ProgramCache cache;
  RenderStats stats;

  std::optional<Scene> scene;
  FeaturePlan plan;
  SceneGeometry geometry;
  SceneBuffers scene_buffers;
  ViewBuffers view_buffers;
  ShadeBuffers shade_buffers;
  std::unique_ptr<CameraPasses> passes;
  // Feature passes; with CLRASTER_WITH_SHADOWS / _TRANSPARENCY off they are
  // not built at all (the plan rejects scenes that need them).
  std::unique_ptr<DepthPasses> depth_passes;
#if CLR_WITH_SHADOWS
  std::unique_ptr<ShadowPlanarPass> planar_pass;
  std::unique_ptr<ShadowVolumePass> volume_pass;
#endif
#if CLR_WITH_TRANSPARENCY
  std::unique_ptr<OitPass> oit_pass;
#endif
  std::uint32_t oit_capacity = 0; // nodes in the pool
  ShadowBuffers shadow_buffers;
  bool shadow_maps_valid = false; // built for the prepared scene (light views are world-space)
  bool read_image = true;         // this frame converts and reads back its image
  // The frame's camera-dependent records, written without blocking: they stay
  // here until the frame's blocking read-back has passed them in the queue.
  // A record list equal to the one the buffer already holds is not written
  // again (a still camera: each write is a queued command the first kernel
  // waits behind).
  template <class T> struct Staged {
    std::vector<T> data;
    cl_mem sent_to = nullptr; // the buffer that holds `data`, or none
    void send(cl::Context& ctx, cl::CommandQueue& q, DeviceBuffer<T>& buffer, std::vector<T> fresh) {
      bool held = sent_to && sent_to == buffer.buffer()() && fresh.size() == data.size() &&
                  (fresh.empty() || std::memcmp(fresh.data(), data.data(), fresh.size() * sizeof(T)) == 0);
      if (held)
        return;
      data = std::move(fresh);
      buffer.upload_async(ctx, q, data);
      sent_to = buffer.buffer()();
    }
  };
  struct ViewStaging {
    Staged<clr_Light> lights;
    Staged<clr_ShadowLight> shadow_lights;
    Staged<clr_ShadowView> shadow_views;
    Staged<clr_ObjectXform> xforms;
  } staging;
  std::uint32_t raster_capacity = 0, bin_capacity = 0;
  MemoryCaps memory_caps; // taken when the scene was prepared

  // Views: the camera (opaque objects), every shadow-map face, every planar
  // slot, every volume slot, then the camera again for the transparent objects.
  bool transparent_view() const {
    return plan.transparency != Transparency::none;
  }
  std::size_t transparent_view_index() const {
    return 1 + plan.shadows.face_count() + std::size_t(plan.planar_shadows) + std::size_t(plan.shadow_volumes);
  }
  std::size_t view_count() const {
    return transparent_view_index() + (transparent_view() ? 1 : 0);
  }
  // The node pool's cap (--oit-memory); its growth is checked against the
  // memory budget like every buffer's.
  std::uint32_t max_oit_nodes() const {
    return std::uint32_t(std::min<std::size_t>(options.oit_memory_cap / sizeof(clr_OitNode), 0xFFFFFFF0u));
  }
  MemoryCaps current_memory_caps() const;
  void check_grown_buffers() const;
  void enqueue_transparent(Launcher& l, const clr_ViewParams& params, const LightSetup& lights);
  void prepare_planar();
  void prepare_volumes();
  void enqueue_volumes(Launcher& l, const clr_ViewParams& camera, const glm::dmat4& camera_view);
  void enqueue_planar(Launcher& l, const clr_ViewParams& camera, const glm::dmat4& camera_view);
  void prepare(const Scene& s);
  RenderResult render_frame(const Camera& camera, const Renderer::FrameOptions& frame);
  clr_ViewParams camera_params(const Camera& camera) const;
  clr_ViewParams with_capacities(clr_ViewParams p) const;
  void reserve_frame_buffers(const clr_ViewParams& params);
  void upload_view_data(const glm::dmat4& camera_view, const LightSetup& lights);
  void enqueue_shadow_maps(Launcher& l);
  void prepare_map_tile_state(cl::Context& ctx);
  void enqueue_frame(Launcher& l, const clr_ViewParams& params, const LightSetup& lights,
                     const glm::dmat4& camera_view);
  bool grow_after_overflow(const std::vector<clr_Counters>& counters);
};

void Renderer::Impl::prepare(const Scene& s) {
  auto t0 = std::chrono::steady_clock::now();
  validate_scene_indices(s); // the plan and the geometry index materials and vertices with them
  scene = s;
  staging = ViewStaging{}; // a new scene's records are written whatever the buffers hold
  plan = make_feature_plan(s, PlanOptions{options.aov, options.oit_memory_cap});
  memory_caps = current_memory_caps();
  check_memory_budget("render", plan.buffers, memory_caps); // before the first allocation
  geometry = build_scene_geometry(s);
  cl::Context& ctx = device.context();
  cl::CommandQueue& q = device.queue();
  SceneBuffers& b = scene_buffers;
  b.vertex_stride = geometry.vertex_stride;
  b.block_count = geometry.vertex_stride / CLR_VERTEX_BLOCK;
  b.tri_count = std::uint32_t(geometry.tris.size());
  b.tri_stride = geometry.tri_stride;
  b.mesh_pos.upload(ctx, q, geometry.positions);
  b.mesh_nrm.upload(ctx, q, geometry.normals);
  b.block_object.upload(ctx, q, geometry.block_object);
  b.vertex_material.upload(ctx, q, geometry.vertex_material);
  b.tris.upload(ctx, q, to_uint4(geometry.tris));
  b.tri_material.upload(ctx, q, geometry.tri_material);
  std::vector<cl_float4> normals(geometry.tris.size());
  std::memcpy(normals.data(), geometry.tri_normal.data(), normals.size() * sizeof(cl_float4));
  b.tri_normal.upload(ctx, q, normals);
  b.materials.upload(ctx, q, geometry.materials);
  passes = std::make_unique<CameraPasses>(cache, plan);
  depth_passes = plan.shadow_maps ? std::make_unique<DepthPasses>(cache, plan) : nullptr;
  shadow_maps_valid = false;
  if (plan.shadows.map_texels) {
    shadow_buffers.maps.reserve(ctx, plan.shadows.map_texels);
    prepare_map_tile_state(ctx);
  }
#if CLR_WITH_SHADOWS
  prepare_planar();
  prepare_volumes();
#endif
#if CLR_WITH_TRANSPARENCY
  oit_pass = plan.transparency != Transparency::none ? std::make_unique<OitPass>(cache, plan) : nullptr;
#endif
  // The plan's first guesses; overflow grows them and re-renders (counted in stats.retries).
  oit_capacity = plan.oit_nodes;
  raster_capacity = plan.raster_capacity;
  bin_capacity = plan.bin_capacity;
  stats.device = device.info().describe();
  stats.plan = plan.describe();
  stats.prepare_ms = ms_since(t0);
  stats.compile = cache.stats();
}

// The smallest of the memory limit, the machine's memory and the device's.
MemoryCaps Renderer::Impl::current_memory_caps() const {
  MemoryCaps caps;
  if (options.memory_limit)
    caps.total = {options.memory_limit, "the memory limit, --memory-limit"};
  caps.total = tighter(caps.total, machine_memory());
  const DeviceInfo& d = device.info();
  if (d.global_mem_bytes)
    caps.device = {d.global_mem_bytes, "the device's global memory, CL_DEVICE_GLOBAL_MEM_SIZE"};
  if (d.max_alloc_bytes)
    caps.single_alloc = {d.max_alloc_bytes, "CL_DEVICE_MAX_MEM_ALLOC_SIZE"};
  return caps;
}

// The plan's buffers with the grown ones at their new sizes, against the caps
// of the prepared scene: growth past the budget fails before it allocates.
void Renderer::Impl::check_grown_buffers() const {
  std::vector<PlannedBuffer> grown = plan.buffers;
  std::string which;
  for (PlannedBuffer& b : grown) {
    std::uint64_t now = b.host                    ? b.bytes
                        : b.name == "setup_tris"  ? std::uint64_t(raster_capacity) * sizeof(clr_RasterTri)
                        : b.name == "bin_tri_ids" ? std::uint64_t(bin_capacity) * 4
                        : b.name == "oit_nodes"   ? std::uint64_t(oit_capacity) * sizeof(clr_OitNode)
                                                  : b.bytes;
    if (now > b.bytes) {
      which += (which.empty() ? "" : ", ") + b.name + " to " + format_bytes(now);
      b.bytes = now;
    }
  }
  check_memory_budget("render (growing " + which + " after an overflow)", grown, memory_caps);
}

clr_ViewParams Renderer::Impl::with_capacities(clr_ViewParams p) const {
  p.tri_count = scene_buffers.tri_count;
  p.raster_capacity = raster_capacity;
  p.bin_capacity = bin_capacity;
  return p;
}

clr_ViewParams Renderer::Impl::camera_params(const Camera& camera) const {
  clr_ViewParams p = camera_view_params(camera, plan.sample_width, plan.sample_height);
  p.samples_log2 = std::uint32_t(plan.samples_log2);
  return with_capacities(p);
}

void Renderer::Impl::reserve_frame_buffers(const clr_ViewParams& params) {
  cl::Context& ctx = device.context();
  const SceneBuffers& b = scene_buffers;
  SampleGrid grid = sample_grid(params);
  std::size_t tiles = std::size_t(params.tiles_x) * params.tiles_y;
  for (const ShadowSlot& s : plan.shadows.slots)
    for (const ShadowFace& f : s.faces)
      tiles = std::max(tiles, std::size_t(f.params.tiles_x) * f.params.tiles_y);
  std::size_t sets = std::size_t(plan.color_sets);
  view_buffers.vtx.reserve(ctx, std::size_t(CLR_VTX_FLOATS) * b.vertex_stride);
  view_buffers.setup_tris.reserve(ctx, raster_capacity);
  view_buffers.reserve_bin_counts(ctx, tiles);
  view_buffers.bin_offsets.reserve(ctx, tiles + 1);
  view_buffers.bin_tri_ids.reserve(ctx, bin_capacity);
  view_buffers.counters.reserve(ctx, kCounterStride * view_count());
  if (plan.runs_vertex_light())
    shade_buffers.vtx_colors.reserve(ctx, 2 * sets * 3 * b.vertex_stride);
  if (plan.runs_face_light())
    shade_buffers.tri_colors.reserve(ctx, 2 * sets * 3 * b.tri_stride);
  // A new or re-laid-out visibility buffer: every tile's content unknown (1).
  bool vis_new = shade_buffers.vis.reserve(ctx, grid.count());
  if (vis_new || shade_buffers.vis_state_tiles_x != params.tiles_x ||
      shade_buffers.vis_state_tiles_y != params.tiles_y) {
    shade_buffers.vis_tile_state.upload(ctx, device.queue(),
                                        std::vector<std::uint32_t>(std::size_t(params.tiles_x) * params.tiles_y, 1u));
    shade_buffers.vis_state_tiles_x = params.tiles_x;
    shade_buffers.vis_state_tiles_y = params.tiles_y;
  }
  if (plan.planar_shadows)
    shadow_buffers.planar_mask.reserve(ctx, grid.count());
  if (plan.shadow_volumes)
    shadow_buffers.volume_stencil.reserve(ctx, grid.count() * std::size_t(plan.shadow_volumes));
  if (plan.transparency == Transparency::linked_list) {
    shade_buffers.oit_heads.reserve(ctx, grid.count());
    shade_buffers.oit_nodes.reserve(ctx, oit_capacity);
  }
  if (plan.transparency == Transparency::weighted)
    shade_buffers.oit_accum.reserve(ctx, 5 * grid.count());
  shade_buffers.color.reserve(ctx, 3 * grid.count());
  std::size_t pixels = std::size_t(plan.width) * plan.height;
  if (options.format == OutputFormat::rgb8)
    shade_buffers.out_rgb8.reserve(ctx, 3 * pixels);
  else
    shade_buffers.out_float.reserve(ctx, 3 * pixels);
}

// Object transforms of every view (camera first, then each shadow face) and
// the shadow records for this camera, uploaded before the frame is enqueued.
void Renderer::Impl::upload_view_data(const glm::dmat4& camera_view, const LightSetup& lights) {
  cl::Context& ctx = device.context();
  cl::CommandQueue& q = device.queue();
  std::vector<clr_ObjectXform> xforms = object_xforms(*scene, geometry, camera_view, true);
  std::vector<clr_ObjectXform> transparent = xforms;
  if (transparent_view())
    for (std::size_t o = 0; o < xforms.size(); ++o) {
      xforms[o].skip = scene->objects[o].transparent ? 1 : 0;      // the opaque pass
      transparent[o].skip = scene->objects[o].transparent ? 0 : 1; // the transparent pass
    }
  for (const ShadowSlot& s : plan.shadows.slots)
    for (const ShadowFace& f : s.faces) {
      // Shadow views: no culling (open meshes and back faces cast), casters only.
      std::vector<clr_ObjectXform> fx = object_xforms(*scene, geometry, f.light_view, false);
      for (std::size_t o = 0; o < fx.size(); ++o)
        fx[o].skip = scene->objects[o].casts_shadows ? 0 : 1;
      xforms.insert(xforms.end(), fx.begin(), fx.end());
    }
  staging.lights.send(ctx, q, scene_buffers.lights, lights.lights);
  std::vector<clr_ShadowLight> shadow_lights;
  std::vector<clr_ShadowView> shadow_views;
  shadow_records(plan.shadows, camera_view, shadow_lights, shadow_views);
  staging.shadow_lights.send(ctx, q, shadow_buffers.lights, std::move(shadow_lights));
  staging.shadow_views.send(ctx, q, shadow_buffers.views, std::move(shadow_views));
  if (!shadow_buffers.maps.buffer()())
    shadow_buffers.maps.reserve(ctx, 16);
  // Planar views rasterise their own triangles as object 0: no culling.
  std::vector<clr_ObjectXform> planar(scene->objects.size(), clr_ObjectXform{});
  for (int k = 0; k < plan.planar_shadows + plan.shadow_volumes; ++k)
    xforms.insert(xforms.end(), planar.begin(), planar.end());
  if (transparent_view())
    xforms.insert(xforms.end(), transparent.begin(), transparent.end());
  staging.xforms.send(ctx, q, view_buffers.xforms, std::move(xforms));
}

#if CLR_WITH_SHADOWS
// Planar slots: casters (every caster but the slot's receivers) and receiver bits per object.
void Renderer::Impl::prepare_planar() {
  cl::Context& ctx = device.context();
  cl::CommandQueue& q = device.queue();
  std::vector<std::uint32_t> receivers(scene->objects.size(), 0);
  planar_pass.reset();
  if (!plan.planar_shadows) {
    shadow_buffers.object_receivers.upload(ctx, q, receivers);
    shadow_buffers.planar_mask.reserve(ctx, 16);
    return;
  }
  std::vector<std::vector<std::uint32_t>> casters;
  for (const ShadowSlot& s : plan.shadows.slots) {
    if (s.method != ShadowMethod::planar)
      continue;
    std::vector<std::uint32_t> c(scene->objects.size());
    for (std::size_t o = 0; o < c.size(); ++o)
      c[o] = scene->objects[o].casts_shadows ? 1 : 0;
    for (int r : s.receivers) {
      c[std::size_t(r)] = 0; // a receiver lies in the plane: it cannot shadow it
      receivers[std::size_t(r)] |= 1u << s.planar_bit;
    }
    casters.push_back(c);
  }
  shadow_buffers.object_receivers.upload(ctx, q, receivers);
  planar_pass = std::make_unique<ShadowPlanarPass>(cache, plan);
  planar_pass->prepare(ctx, q, casters, scene_buffers.tri_count);
}

void Renderer::Impl::prepare_volumes() {
  volume_pass.reset();
  if (!plan.shadow_volumes) {
    shadow_buffers.volume_stencil.reserve(device.context(), 16);
    return;
  }
  std::vector<std::uint32_t> casters(scene->objects.size());
  for (std::size_t o = 0; o < casters.size(); ++o)
    casters[o] = scene->objects[o].casts_shadows ? 1 : 0;
  volume_pass = std::make_unique<ShadowVolumePass>(cache, plan);
  std::vector<cl_int4> adjacency = triangle_adjacency(geometry);
  volume_pass->prepare(device.context(), device.queue(), adjacency, casters, closed_objects(geometry, adjacency),
                       scene_buffers.tri_count);
}

// After the camera's raster: each volume slot's z-fail count into its stencil plane.
void Renderer::Impl::enqueue_volumes(Launcher& l, const clr_ViewParams& camera, const glm::dmat4& camera_view) {
  CameraPasses& p = *passes;
  SampleGrid grid = sample_grid(camera);
  p.clear.u32(l, shadow_buffers.volume_stencil.buffer(), grid.count() * std::size_t(plan.shadow_volumes), 0);
  std::size_t view = 1 + plan.shadows.face_count() + std::size_t(plan.planar_shadows);
  for (const ShadowSlot& s : plan.shadows.slots) {
    if (s.method != ShadowMethod::volume)
      continue;
    view_buffers.select_view(view++, scene->objects.size());
    VolumeSlotInputs in;
    in.light_view = s.emitter.type == LightType::directional
                        ? glm::dvec4(glm::normalize(glm::dmat3(camera_view) * s.emitter.direction), 0.0)
                        : camera_view * glm::dvec4(s.emitter.position, 1.0);
    in.reach = s.volume_reach;
    cl::Buffer plane = shadow_buffers.volume_stencil.sub(std::size_t(s.volume_plane) * grid.count(), grid.count());
    Launcher::Scope scope(l, "shadow volume: light " + std::to_string(s.emitter.scene_light));
    volume_pass->enqueue(l, p.clear, p.bin, in, scene_buffers, view_buffers, camera, plane, shade_buffers.vis.buffer(),
                         grid.pitch);
  }
}

// After the camera's vertex stage: each planar slot's projected casters into planar_mask.
void Renderer::Impl::enqueue_planar(Launcher& l, const clr_ViewParams& camera, const glm::dmat4& camera_view) {
  CameraPasses& p = *passes;
  SampleGrid grid = sample_grid(camera);
  p.clear.u32(l, shadow_buffers.planar_mask.buffer(), grid.count(), 0);
  std::size_t view = 1 + plan.shadows.face_count(), index = 0;
  for (const ShadowSlot& s : plan.shadows.slots) {
    if (s.method != ShadowMethod::planar)
      continue;
    view_buffers.select_view(view++, scene->objects.size());
    PlanarSlotInputs in;
    glm::dvec3 n = glm::normalize(glm::dmat3(camera_view) * glm::dvec3(s.plane));
    glm::dvec3 on_plane = glm::dvec3(camera_view * glm::dvec4(-s.plane.w * glm::dvec3(s.plane), 1.0));
    in.plane_view = glm::dvec4(n, -glm::dot(n, on_plane));
    in.light_view = s.emitter.type == LightType::directional
                        ? glm::dvec4(glm::normalize(glm::dmat3(camera_view) * s.emitter.direction), 0.0)
                        : camera_view * glm::dvec4(s.emitter.position, 1.0);
    in.bit = 1u << s.planar_bit;
    Launcher::Scope scope(l, "planar shadow: light " + std::to_string(s.emitter.scene_light));
    planar_pass->enqueue(l, p.clear, p.bin, index++, in, scene_buffers, view_buffers, camera,
                         shadow_buffers.planar_mask.buffer(), grid.pitch);
  }
}

#endif

#if CLR_WITH_TRANSPARENCY
// The transparent objects through setup and binning again, their fragments
// shaded into the per-pixel lists (after the opaque raster: lists keep only
// fragments in front of the opaque surface).
void Renderer::Impl::enqueue_transparent(Launcher& l, const clr_ViewParams& params, const LightSetup& lights) {
  CameraPasses& p = *passes;
  SampleGrid grid = sample_grid(params);
  view_buffers.select_view(transparent_view_index(), scene->objects.size());
  {
    Launcher::Scope scope(l, "transparency setup");
    p.clear.u32(l, view_buffers.view_counters, sizeof(clr_Counters) / 4, 0);
    if (plan.transparency == Transparency::linked_list)
      p.clear.u32(l, shade_buffers.oit_heads.buffer(), grid.count(), CLR_OIT_END);
    p.setup.enqueue(l, scene_buffers, view_buffers, params);
    p.bin.enqueue(l, p.clear, view_buffers, params);
  }
  oit_pass->before_shade(l, OitFrame{scene_buffers, shade_buffers, shadow_buffers, view_buffers, params, lights.params,
                                     grid, oit_capacity});
}

#endif

// Every face's tile states, at 128-byte-aligned offsets (sub-buffers), all 1:
// the atlas's content is not known after a (re)allocation or a new layout.
void Renderer::Impl::prepare_map_tile_state(cl::Context& ctx) {
  std::vector<std::size_t>& offsets = shadow_buffers.map_tile_offsets;
  offsets.clear();
  std::size_t total = 0;
  for (const ShadowSlot& s : plan.shadows.slots)
    for (const ShadowFace& f : s.faces) {
      offsets.push_back(total);
      total += (std::size_t(f.params.tiles_x) * f.params.tiles_y + 31) / 32 * 32;
    }
  shadow_buffers.map_tile_state.upload(ctx, device.queue(),
                                       std::vector<std::uint32_t>(std::max<std::size_t>(total, 1), 1u));
}

// Depth-only pipeline for every shadow-map face, into its part of the atlas.
void Renderer::Impl::enqueue_shadow_maps(Launcher& l) {
  CameraPasses& p = *passes;
  std::size_t view = 1, objects = scene->objects.size(), face_index = 0;
  for (const ShadowSlot& s : plan.shadows.slots) {
    std::string stage = shadow_stage_name(*scene, s);
    for (const ShadowFace& f : s.faces) {
      view_buffers.select_view(view++, objects);
      clr_ViewParams params = with_capacities(f.params);
      std::size_t texels = std::size_t(f.params.width) * f.params.tiles_y * CLR_TILE_H;
      cl::Buffer face = shadow_buffers.maps.sub(f.map_offset, texels);
      cl::Buffer tile_state = shadow_buffers.map_tile_state.sub(shadow_buffers.map_tile_offsets[face_index++],
                                                                std::size_t(f.params.tiles_x) * f.params.tiles_y);
      Launcher::Scope scope(l, stage); // its counters: cleared with every view's at the frame's start
      depth_passes->vertex.transform(l, scene_buffers, view_buffers, params);
      depth_passes->setup.enqueue(l, scene_buffers, view_buffers, params);
      p.bin.enqueue(l, p.clear, view_buffers, params);
      depth_passes->raster.enqueue(l, view_buffers, params, face, f.params.width, nullptr, &tile_state);
    }
  }
}

void Renderer::Impl::enqueue_frame(Launcher& l, const clr_ViewParams& params, const LightSetup& lights,
                                   const glm::dmat4& camera_view) {
  CameraPasses& p = *passes;
  SampleGrid grid = sample_grid(params);
  // Every view's counters, so views that do not run this frame (reused
  // shadow maps) read as zero.
  p.clear.u32(l, view_buffers.counters.buffer(), view_count() * kCounterStride * sizeof(clr_Counters) / 4, 0);
  if (depth_passes && !shadow_maps_valid)
    enqueue_shadow_maps(l);
  view_buffers.select_view(0, scene->objects.size());
  view_buffers.camera_xforms = view_buffers.view_xforms; // counters cleared above
  // No clear of vis: raster_tiles stores every row of every tile but the empty
  // ones its tile state says are CLEAR already.
  p.vertex.transform(l, scene_buffers, view_buffers, params);
  p.vertex.light(l, scene_buffers, view_buffers, shade_buffers, lights.params, params);
  p.setup.enqueue(l, scene_buffers, view_buffers, params);
  p.bin.enqueue(l, p.clear, view_buffers, params);
  p.raster.enqueue(l, view_buffers, params, shade_buffers.vis.buffer(), grid.pitch, nullptr,
                   &shade_buffers.vis_tile_state.buffer());
#if CLR_WITH_SHADOWS
  if (planar_pass)
    enqueue_planar(l, params, camera_view);
  if (volume_pass)
    enqueue_volumes(l, params, camera_view);
#endif
#if CLR_WITH_TRANSPARENCY
  if (oit_pass)
    enqueue_transparent(l, params, lights);
#endif
  p.shade.enqueue(l, scene_buffers, view_buffers, shade_buffers, shadow_buffers, params, lights.params, grid);
#if CLR_WITH_TRANSPARENCY
  if (oit_pass) {
    oit_pass->after_shade(l, OitFrame{scene_buffers, shade_buffers, shadow_buffers, view_buffers, params, lights.params,
                                      grid, oit_capacity});
  }
#endif
  if (read_image)
    p.output.enqueue(l, shade_buffers, grid, params.samples_log2, plan.width, plan.height,
                     options.format == OutputFormat::rgb8 ? PixelFormat::rgb8 : PixelFormat::float_rgb, options.srgb);
}

// Grows setup_tris / bin_tri_ids to what the views needed; true when a view overflowed.
bool Renderer::Impl::grow_after_overflow(const std::vector<clr_Counters>& counters) {
  std::uint32_t need_raster = 0, need_bin = 0;
  for (std::size_t v = 0; v < view_count(); ++v) {
    const clr_Counters& c = counters[v * kCounterStride];
    need_raster = std::max(need_raster, c.raster_tris);
    need_bin = std::max(need_bin, c.bin_entries);
  }
  if (need_raster > raster_capacity) {
    raster_capacity = need_raster + need_raster / 4;
    bin_capacity = std::max(bin_capacity, 2 * raster_capacity);
    return true; // bin counts of the overflowing view were incomplete: recount first
  }
  if (need_bin > bin_capacity) {
    bin_capacity = need_bin + need_bin / 4;
    return true;
  }
  if (plan.transparency == Transparency::linked_list) {
    std::uint32_t need = counters[transparent_view_index() * kCounterStride].oit_nodes;
    std::uint32_t cap = max_oit_nodes();
    if (need > oit_capacity && oit_capacity < cap) { // grow up to the memory cap, then drop (counted)
      oit_capacity = std::min<std::uint32_t>(
          std::uint32_t(std::min<std::uint64_t>(std::uint64_t(need) + need / 8 + 1024, 0xFFFFFFF0u)), cap);
      return true;
    }
  }
  return false;
}

RenderResult Renderer::Impl::render_frame(const Camera& camera, const Renderer::FrameOptions& frame) {
  if (frame.rebuild_shadow_maps)
    shadow_maps_valid = false;
  read_image = frame.image;
  if (!scene)
    throw std::logic_error("Renderer::render_frame before prepare");
  // The frame's wall time counts the camera-dependent uploads too.
  auto frame_start = std::chrono::steady_clock::now();
  glm::dmat4 view = look_at(camera.eye, camera.target, camera.up);
  LightSetup lights = light_setup(*scene, view);
  cl::CommandQueue& q = device.queue();
  upload_view_data(view, lights);
  stats.retries = 0;
  RenderResult result;
  result.width = int(plan.width);
  result.height = int(plan.height);
  for (int attempt = 0;; ++attempt) {
    auto t0 = attempt == 0 ? frame_start : std::chrono::steady_clock::now();
    clr_ViewParams params = camera_params(camera);
    reserve_frame_buffers(params);
    Launcher launcher(q, options.work_groups);
    enqueue_frame(launcher, params, lights, view);
    std::vector<clr_Counters> counters = view_buffers.counters.download(q, kCounterStride * view_count());
    std::size_t pixels = std::size_t(plan.width) * plan.height;
    if (!read_image) {
      // The frame stays in device memory.
    } else if (options.format == OutputFormat::rgb8) {
      result.rgb8 = shade_buffers.out_rgb8.download(q, 3 * pixels);
    } else {
      result.rgb = shade_buffers.out_float.download(q, 3 * pixels);
    }
    stats.stages = launcher.collect();
    stats.frame_wall_ms = ms_since(t0);
    const clr_Counters& c = counters.front();
    if (grow_after_overflow(counters)) {
      if (attempt >= kMaxRetries)
        throw std::runtime_error("render: buffers still overflow after " + std::to_string(kMaxRetries) + " retries");
      check_grown_buffers();
      ++stats.retries;
      continue;
    }
    stats.frame_device_ms = 0;
    for (const StageTime& s : stats.stages)
      stats.frame_device_ms += s.ms;
    stats.counters = {scene_buffers.tri_count, c.culled,      c.outside,  c.clipped,
                      c.raster_tris,           c.bin_entries, c.fragments};
    if (plan.transparency == Transparency::linked_list) {
      const clr_Counters& t = counters[transparent_view_index() * kCounterStride];
      stats.counters.oit_stored = std::min(t.oit_nodes, oit_capacity);
      stats.counters.oit_dropped = t.oit_nodes - stats.counters.oit_stored;
      stats.counters.oit_max_list = t.oit_max_list;
      stats.counters.image_samples = std::uint64_t(plan.sample_width) * plan.sample_height;
      stats.counters.oit_pool_bytes = std::uint64_t(oit_capacity) * sizeof(clr_OitNode);
    }
    stats.compile = cache.stats();
    shadow_maps_valid = true;
    return result;
  }
}

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

namespace {
// The host's own allocations fail as the device's do: a clr::MemoryError.
template <class F> decltype(auto) host_memory_checked(F&& f) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    throw MemoryError("render: out of host memory (std::bad_alloc); lower the image size, samples or the meshes' "
                      "size, or raise what the process may use");
  }
}
} // namespace

void Renderer::prepare(const Scene& scene) {
  host_memory_checked([&] { impl_->prepare(scene); });
}

RenderResult Renderer::render_frame(const Camera* camera) {
  return render_frame(camera, FrameOptions{});
}

RenderResult Renderer::render_frame(const Camera* camera, const FrameOptions& frame) {
  if (!impl_->scene)
    throw std::logic_error("Renderer::render_frame before prepare");
  return host_memory_checked([&] { return impl_->render_frame(camera ? *camera : impl_->scene->camera, frame); });
}

RenderResult Renderer::render(const Scene& scene) {
  prepare(scene);
  return render_frame();
}

const RenderStats& Renderer::stats() const {
  return impl_->stats;
}
std::string Renderer::device_description() const {
  return impl_->device.info().describe();
}

std::string RenderStats::describe() const {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  s << "device: " << device << "\n";
  s << "compile: " << compile.compile_ms << " ms (" << compile.built_from_source << " built, "
    << compile.loaded_from_disk << " from disk cache, " << compile.reused_in_memory << " reused in memory)\n";
  for (const std::string& p : compile.programs)
    s << "  program " << p << "\n";
  s << "prepare: " << prepare_ms << " ms (upload, plan, passes; includes compile)\n";
  s << "frame: " << frame_device_ms << " ms device, " << frame_wall_ms << " ms wall";
  if (retries)
    s << ", " << retries << " re-render(s) after buffer growth";
  s << "\n";
  auto line = [&s](const StageTime& st, const char* indent) {
    s << indent << st.stage << ": " << st.ms << " ms (" << st.launches << " launch" << (st.launches == 1 ? "" : "es")
      << ")\n";
  };
  for (const StageTime& st : stages) {
    line(st, "  ");
    for (const StageTime& part : st.parts)
      line(part, "    ");
  }
  s << "triangles: " << counters.triangles_in << " in, " << counters.culled << " culled, " << counters.outside
    << " outside, " << counters.clipped << " clipped, " << counters.raster_triangles << " rasterised\n";
  s << "bin entries: " << counters.bin_entries << ", fragments tested: " << counters.fragments << "\n";
  if (counters.oit_pool_bytes)
    s << "transparency: " << counters.oit_stored << " fragments stored ("
      << double(counters.oit_stored) / double(std::max<std::uint64_t>(1, counters.image_samples))
      << " per sample, at most " << counters.oit_max_list << " at one), " << counters.oit_dropped
      << " dropped (memory cap), pool " << counters.oit_pool_bytes / (1024 * 1024) << " MiB\n";
  return s.str();
}

} // namespace clr
