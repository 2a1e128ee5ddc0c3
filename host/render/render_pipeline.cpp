#include "render/render_pipeline.hpp"

#include "passes/bin_pass.hpp"
#include "passes/clear_pass.hpp"
#include "passes/oit_pass.hpp" // built only with CLRASTER_WITH_TRANSPARENCY (the calls below)
#include "passes/output_pass.hpp"
#include "passes/raster_pass.hpp"
#include "passes/setup_pass.hpp"
#include "passes/shade_pass.hpp"
#include "passes/vertex_pass.hpp"
#include "render/scene_motion.hpp"
#include "render/shadow_passes.hpp"
#include "scene/scene_indices.hpp"

#include <chrono>
#include <cstdlib>
#include <stdexcept>

namespace clr {

// The passes of the camera view, created from the plan (only what it needs).
struct CameraPasses {
  CameraPasses(ProgramCache& cache, const FeaturePlan& plan)
      : clear(cache), vertex(cache, plan, false), setup(cache, plan, false), bin(cache),
        raster(cache, RasterMode::visibility, plan.program("raster.cl").defines), shade(cache, plan), output(cache) {}
  ClearPass clear;
  VertexPass vertex;
  SetupPass setup;
  BinPass bin;
  RasterPass raster;
  ShadePass shade;
  OutputPass output;
};

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::filesystem::path cache_dir(const RenderOptions& o) {
  if (!o.disk_cache)
    return {};
  return o.cache_dir.empty() ? ProgramCache::default_disk_dir() : o.cache_dir;
}

// "No disk cache" (--no-cache, CLRASTER_CACHE_DIR=off) means the shared one too.
std::filesystem::path shared_cache_dir(const RenderOptions& o) {
  const char* user_dir = std::getenv("CLRASTER_CACHE_DIR");
  if (!o.disk_cache || o.shared_cache_dir == "off" ||
      (o.cache_dir.empty() && user_dir && std::string(user_dir) == "off"))
    return {};
  return o.shared_cache_dir.empty() ? ProgramCache::default_shared_dir() : o.shared_cache_dir;
}

} // namespace

RenderPipeline::RenderPipeline(const RenderOptions& options)
    : options_(options), device_(options.device),
      cache_(device_, cache_dir(options), tile_height_defines(options.tile_height), shared_cache_dir(options),
             kernel_lanes(options.lanes)) {}

RenderPipeline::~RenderPipeline() = default;

void RenderPipeline::prepare(const Scene& s) {
  auto t0 = std::chrono::steady_clock::now();
  validate_scene_indices(s); // the plan and the geometry index materials and vertices with them
  scene_ = s;
  geometry_ = build_scene_geometry(s);
  plan_ = make_feature_plan(s, PlanOptions{options_.aov, options_.oit_memory_cap, options_.tile_height},
                            geometry_layout(geometry_));
  memory_caps_ = current_memory_caps();
  check_memory_budget("render", plan_.buffers, memory_caps_); // before the first allocation
  views_ = ViewLayout(plan_);
  policy_ = CapacityPolicy(options_.oit_memory_cap, plan_.transparency == Transparency::linked_list);
  capacities_ = policy_.first(std::uint32_t(geometry_.tris.size()),
                              frame_buffer_sizes(plan_, geometry_layout(geometry_), {}).samples);
  cl::Context& ctx = device_.context();
  cl::CommandQueue& q = device_.queue();
  upload_scene_buffers(ctx, q, geometry_, scene_buffers_);
  upload_texture_buffers(ctx, q, s, plan_.texture_buffers, scene_buffers_);
  lights_.reset(); // a new scene's records are written whatever the buffers hold
  xforms_.reset();
  passes_ = std::make_unique<CameraPasses>(cache_, plan_);
  shadows_ = std::make_unique<ShadowPasses>(cache_, plan_);
  shadows_->prepare(ctx, q, s, geometry_, scene_buffers_.tri_count);
#if CLR_WITH_TRANSPARENCY
  oit_ = plan_.transparency != Transparency::none ? std::make_unique<OitPass>(cache_, plan_) : nullptr;
#endif
  stats_.device = device_.info().describe();
  stats_.lanes = cache_.lanes();
  stats_.plan = plan_.describe();
  stats_.prepare_ms = ms_since(t0);
  stats_.compile = cache_.stats();
}

// The lights and object records are written per frame already (Staged), so a
// moved scene needs its shadow plan again (light views, volume reach, the
// directional maps fitted to the moved bounds), and a slot's maps are
// rebuilt only when its light views changed or a shadow caster moved.
void RenderPipeline::update(const Scene& s) {
  if (!scene_ || !differs_only_in_motion(*scene_, s))
    return prepare(s);
  FeaturePlan next = make_feature_plan(s, PlanOptions{options_.aov, options_.oit_memory_cap, options_.tile_height},
                                       geometry_layout(geometry_));
  if (!same_plan_structure(plan_, next))
    return prepare(s);
  const std::vector<bool> unchanged = unchanged_shadow_maps(*scene_, plan_, s, next);
  for (std::size_t slot = 0; slot < unchanged.size(); ++slot)
    if (!unchanged[slot])
      shadows_->invalidate_map(slot);
  plan_.shadows = std::move(next.shadows); // the passes read the plan they were built from
  scene_->camera = s.camera;
  scene_->lights = s.lights;
  for (std::size_t i = 0; i < s.objects.size(); ++i)
    scene_->objects[i].model = s.objects[i].model;
  scene_->animation = s.animation;
}

clr_ViewParams RenderPipeline::camera_params(const Camera& camera) const {
  clr_ViewParams p = camera_view_params(camera, plan_.sample_width, plan_.sample_height, plan_.tile_h_log2);
  p.samples_log2 = std::uint32_t(plan_.samples_log2);
  return with_capacities(p, scene_buffers_.tri_count, capacities_);
}

void RenderPipeline::reserve_frame_buffers(const clr_ViewParams& camera) {
  cl::Context& ctx = device_.context();
  FrameBufferSizes sizes = frame_buffer_sizes(plan_, geometry_layout(geometry_), capacities_);
  view_buffers_.reserve(ctx, sizes, views_.count());
  shade_buffers_.reserve(ctx, device_.queue(), sizes, camera, options_.format == OutputFormat::rgb8);
  shadows_->reserve(ctx, sizes);
}

// Every view's object records, the lights and the shadow records for this
// camera, written before the frame is enqueued.
void RenderPipeline::upload_view_records(const glm::dmat4& camera_view, const LightSetup& lights,
                                         const clr_ViewParams& camera) {
  cl::Context& ctx = device_.context();
  cl::CommandQueue& q = device_.queue();
  lights_.send(ctx, q, scene_buffers_.lights, lights.lights);
  shadows_->upload_records(ctx, q, camera_view);
  xforms_.send(ctx, q, view_buffers_.xforms,
               views_.object_records(*scene_, geometry_, plan_.shadows, camera_view, &camera));
}

void RenderPipeline::enqueue_frame(Launcher& l, const clr_ViewParams& camera, const LightSetup& lights,
                                   const glm::dmat4& camera_view) {
  CameraPasses& p = *passes_;
  SampleGrid grid = sample_grid(camera);
  std::size_t objects = scene_->objects.size();
  ShadowFrame light_views{l, p.clear, p.bin, scene_buffers_, view_buffers_, views_, objects};
  // Every view's counters, so views that do not run this frame (reused
  // shadow maps) read as zero.
  p.clear.u32(l, view_buffers_.counters.buffer(), views_.count() * kCounterStride * sizeof(clr_Counters) / 4, 0);
  shadows_->enqueue_maps(light_views, capacities_);
  view_buffers_.select_view(ViewLayout::camera(), objects);
  view_buffers_.camera_xforms = view_buffers_.view_xforms;
  // No clear of vis: raster_tiles stores every row of every tile but the empty
  // ones its tile state says are CLEAR already.
  p.vertex.transform(l, scene_buffers_, view_buffers_, camera);
  p.vertex.light(l, scene_buffers_, view_buffers_, shade_buffers_, lights.params, camera);
  p.setup.enqueue(l, scene_buffers_, view_buffers_, camera);
  p.bin.enqueue(l, p.clear, view_buffers_, camera);
  p.raster.enqueue(l, view_buffers_, camera, shade_buffers_.vis.buffer(), grid.pitch, nullptr,
                   &shade_buffers_.vis_tile_state.buffer(), &scene_buffers_);
  shadows_->enqueue_planar(light_views, camera, camera_view);
  shadows_->enqueue_volumes(light_views, camera, camera_view, shade_buffers_.vis.buffer());
  if (oit_)
    enqueue_transparent(l, camera, lights);
  p.shade.enqueue(l, scene_buffers_, view_buffers_, shade_buffers_, shadows_->buffers(), camera, lights.params, grid);
#if CLR_WITH_TRANSPARENCY
  if (oit_)
    oit_->after_shade(l, OitFrame{scene_buffers_, shade_buffers_, shadows_->buffers(), view_buffers_, camera,
                                  lights.params, grid, capacities_.oit_nodes});
#endif
  if (read_image_)
    p.output.enqueue(l, shade_buffers_, grid, camera.samples_log2, plan_.width, plan_.height,
                     options_.format == OutputFormat::rgb8 ? PixelFormat::rgb8 : PixelFormat::float_rgb, options_.srgb);
}

// The transparent objects through setup and binning again, their fragments
// shaded into the per-pixel lists (after the opaque raster: lists keep only
// fragments in front of the opaque surface).
void RenderPipeline::enqueue_transparent(Launcher& l, const clr_ViewParams& camera, const LightSetup& lights) {
#if CLR_WITH_TRANSPARENCY
  CameraPasses& p = *passes_;
  SampleGrid grid = sample_grid(camera);
  view_buffers_.select_view(views_.transparent(), scene_->objects.size());
  {
    Launcher::Scope scope(l, "transparency setup");
    p.clear.u32(l, view_buffers_.view_counters, sizeof(clr_Counters) / 4, 0);
    if (plan_.transparency == Transparency::linked_list)
      p.clear.u32(l, shade_buffers_.oit_heads.buffer(), grid.count(), CLR_OIT_END);
    p.setup.enqueue(l, scene_buffers_, view_buffers_, camera);
    p.bin.enqueue(l, p.clear, view_buffers_, camera);
  }
  oit_->before_shade(l, OitFrame{scene_buffers_, shade_buffers_, shadows_->buffers(), view_buffers_, camera,
                                 lights.params, grid, capacities_.oit_nodes});
#else
  (void)l, (void)camera, (void)lights;
#endif
}

void RenderPipeline::read_image(RenderResult& result) {
  cl::CommandQueue& q = device_.queue();
  std::size_t values = 3 * std::size_t(plan_.width) * plan_.height;
  if (!read_image_)
    return; // the frame stays in device memory
  if (options_.format == OutputFormat::rgb8)
    result.rgb8 = shade_buffers_.out_rgb8.download(q, values);
  else
    result.rgb = shade_buffers_.out_float.download(q, values);
}

// The most any view needed of the device-sized buffers.
FrameNeeds RenderPipeline::needs(const std::vector<clr_Counters>& counters) const {
  FrameNeeds n;
  for (std::size_t v = 0; v < views_.count(); ++v) {
    const clr_Counters& c = counters[v * kCounterStride];
    n.raster_tris = std::max(n.raster_tris, c.raster_tris);
    n.bin_entries = std::max(n.bin_entries, c.bin_entries);
  }
  if (views_.has_transparent())
    n.oit_nodes = counters[views_.transparent() * kCounterStride].oit_nodes;
  return n;
}

void RenderPipeline::record_counters(const std::vector<clr_Counters>& counters) {
  const clr_Counters& c = counters[ViewLayout::camera() * kCounterStride];
  stats_.counters = {
      scene_buffers_.tri_count, c.culled, c.outside, c.clipped, c.raster_tris, c.bin_entries, c.fragments};
  if (plan_.transparency == Transparency::linked_list) {
    const clr_Counters& t = counters[views_.transparent() * kCounterStride];
    stats_.counters.oit_stored = std::min(t.oit_nodes, capacities_.oit_nodes);
    stats_.counters.oit_dropped = t.oit_nodes - stats_.counters.oit_stored;
    stats_.counters.oit_max_list = t.oit_max_list;
    stats_.counters.image_samples = std::uint64_t(plan_.sample_width) * plan_.sample_height;
    stats_.counters.oit_pool_bytes = std::uint64_t(capacities_.oit_nodes) * sizeof(clr_OitNode);
  }
}

// The smallest of the memory limit, the machine's memory and the device's.
MemoryCaps RenderPipeline::current_memory_caps() const {
  MemoryCaps caps;
  if (options_.memory_limit)
    caps.total = {options_.memory_limit, "the memory limit, --memory-limit"};
  caps.total = tighter(caps.total, machine_memory());
  const DeviceInfo& d = device_.info();
  if (d.global_mem_bytes)
    caps.device = {d.global_mem_bytes, "the device's global memory, CL_DEVICE_GLOBAL_MEM_SIZE"};
  if (d.max_alloc_bytes)
    caps.single_alloc = {d.max_alloc_bytes, "CL_DEVICE_MAX_MEM_ALLOC_SIZE"};
  return caps;
}

// The plan's buffers with the grown ones at their new sizes, against the caps
// of the prepared scene: growth past the budget fails before it allocates.
void RenderPipeline::check_grown_buffers() const {
  FrameBufferSizes now = frame_buffer_sizes(plan_, geometry_layout(geometry_), capacities_);
  std::vector<PlannedBuffer> grown = plan_.buffers;
  std::string which;
  for (PlannedBuffer& b : grown) {
    std::uint64_t bytes = b.host                    ? b.bytes
                          : b.name == "setup_tris"  ? DeviceBuffer<clr_RasterTri>::allocation_bytes(now.setup_tris)
                          : b.name == "bin_tri_ids" ? DeviceBuffer<std::uint32_t>::allocation_bytes(now.bin_tri_ids)
                          : b.name == "oit_nodes"   ? DeviceBuffer<clr_OitNode>::allocation_bytes(now.oit_nodes)
                                                    : b.bytes;
    if (bytes > b.bytes) {
      which += (which.empty() ? "" : ", ") + b.name + " to " + format_bytes(bytes);
      b.bytes = bytes;
    }
  }
  check_memory_budget("render (growing " + which + " after an overflow)", grown, memory_caps_);
}

RenderResult RenderPipeline::render_frame(const Camera& camera, const Renderer::FrameOptions& frame) {
  if (!scene_)
    throw std::logic_error("Renderer::render_frame before prepare");
  if (frame.rebuild_shadow_maps)
    shadows_->invalidate_maps();
  read_image_ = frame.image;
  // The frame's wall time counts the camera-dependent uploads too.
  auto frame_start = std::chrono::steady_clock::now();
  glm::dmat4 view = look_at(camera.eye, camera.target, camera.up);
  LightSetup lights = light_setup(*scene_, view);
  upload_view_records(view, lights, camera_params(camera));
  stats_.retries = 0;
  RenderResult result;
  result.width = int(plan_.width);
  result.height = int(plan_.height);
  for (int attempt = 0;; ++attempt) {
    auto t0 = attempt == 0 ? frame_start : std::chrono::steady_clock::now();
    clr_ViewParams params = camera_params(camera);
    reserve_frame_buffers(params);
    Launcher launcher(device_.queue(), options_.work_groups);
    enqueue_frame(launcher, params, lights, view);
    std::vector<clr_Counters> counters =
        view_buffers_.counters.download(device_.queue(), kCounterStride * views_.count());
    read_image(result);
    stats_.stages = launcher.collect();
    stats_.frame_wall_ms = ms_since(t0);
    if (policy_.grow(capacities_, needs(counters))) {
      if (attempt >= CapacityPolicy::kMaxRetries)
        throw std::runtime_error("render: buffers still overflow after " + std::to_string(CapacityPolicy::kMaxRetries) +
                                 " retries");
      check_grown_buffers();
      ++stats_.retries;
      continue;
    }
    stats_.frame_device_ms = 0;
    for (const StageTime& s : stats_.stages)
      stats_.frame_device_ms += s.ms;
    record_counters(counters);
    cache_.save_pending_binaries(); // now with the kernels compiled for this frame's work-group sizes
    stats_.compile = cache_.stats();
    shadows_->maps_built();
    return result;
  }
}

std::vector<AllocatedBuffer> RenderPipeline::allocated_buffers() const {
  std::vector<AllocatedBuffer> out;
  scene_buffers_.report(out);
  view_buffers_.report(out);
  shade_buffers_.report(out);
  if (shadows_)
    shadows_->report(out);
  return out;
}

} // namespace clr
