#include "support/raster_harness.hpp"

#include <algorithm>

#include "passes/bin_pass.hpp"
#include "passes/clear_pass.hpp"
#include "passes/setup_pass.hpp"
#include "render/feature_plan.hpp"

namespace clr::test {
namespace {

// Fills the view buffers as if vertex_transform had produced the given vertices.
void load_vertices(ClEnv& env, const std::vector<HarnessTri>& tris, SceneBuffers& scene, ViewBuffers& view,
                   const HarnessOptions& o) {
  std::uint32_t n = std::uint32_t(tris.size() * 3);
  std::uint32_t stride = tiles_across(n, CLR_VERTEX_BLOCK) * CLR_VERTEX_BLOCK;
  std::vector<float> vtx(std::size_t(CLR_VTX_FLOATS) * stride, 0.0f);
  std::vector<cl_uint4> t(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      std::size_t v = 3 * i + k;
      vtx[CLR_VTX_AT(CLR_VTX_X, v, stride)] = tris[i].v[k].X;
      vtx[CLR_VTX_AT(CLR_VTX_Y, v, stride)] = tris[i].v[k].Y;
      vtx[CLR_VTX_AT(CLR_VTX_W, v, stride)] = tris[i].v[k].W;
      vtx[CLR_VTX_AT(CLR_VTX_D, v, stride)] = tris[i].v[k].D;
      vtx[CLR_VTX_AT(CLR_VTX_NZ, v, stride)] = 1.0f;
      t[i].s[k] = cl_uint(v);
    }
    t[i].s[3] = 0;
  }
  cl::Context& ctx = env.device.context();
  cl::CommandQueue& q = env.device.queue();
  view.vtx.upload(ctx, q, vtx);
  scene.tris.upload(ctx, q, t);
  scene.tri_material.upload(ctx, q, std::vector<std::uint32_t>(tris.size(), 0));
  scene.tri_normal.upload(ctx, q, std::vector<cl_float4>(tris.size(), cl_float4{{0, 0, 1, 0}}));
  clr_ObjectXform x{};
  x.shading = CLR_SHADING_PHONG;
  x.cull_back = o.cull_back ? 1 : 0;
  view.xforms.upload(ctx, q, std::vector<clr_ObjectXform>{x});
  scene.vertex_stride = stride;
  scene.tri_count = std::uint32_t(tris.size());
  scene.tri_stride = tiles_across(scene.tri_count, CLR_VERTEX_BLOCK) * CLR_VERTEX_BLOCK;
}

clr_ViewParams harness_view(const HarnessOptions& o, std::uint32_t tri_count) {
  clr_ViewParams p{};
  p.width = std::uint32_t(o.width);
  p.height = std::uint32_t(o.height);
  p.tiles_x = tiles_across(p.width, CLR_TILE_W);
  p.tiles_y = tiles_across(p.height, CLR_TILE_H);
  p.tile_h_log2 = CLR_TILE_H_LOG2;
  p.orthographic = o.orthographic ? 1 : 0;
  p.near = o.near;
  p.far = o.far;
  p.proj_x = p.proj_y = 1.0f;
  p.tri_count = tri_count;
  p.raster_capacity = tri_count * CLR_MAX_CLIP_TRIS + 16;
  return p;
}

} // namespace

// Waits for binning, reverses each tile's range of bin_tri_ids on the host and
// writes it back (test-only: the render path never reads bins back).
static void reverse_tile_lists(Launcher& l, ViewBuffers& view, std::size_t tiles, std::uint32_t capacity) {
  cl::CommandQueue& q = l.queue();
  l.collect();
  std::vector<std::uint32_t> offsets = view.bin_offsets.download(q, tiles + 1);
  std::vector<std::uint32_t> ids = view.bin_tri_ids.download(q, capacity);
  for (std::size_t t = 0; t < tiles; ++t) {
    std::uint32_t b = std::min(offsets[t], capacity), e = std::min(offsets[t + 1], capacity);
    std::reverse(ids.begin() + b, ids.begin() + e);
  }
  view.bin_tri_ids.upload(cl_env().device.context(), q, ids);
}

// One pass of setup, bin and raster over `tris` into `target` (cleared first
// unless `keep_target`); depth-only mode keeps `tile_state` as the map path does.
static HarnessResult raster_pass(const std::vector<HarnessTri>& tris, RasterMode mode, const HarnessOptions& o,
                                 DeviceBuffer<std::uint64_t>& target, DeviceBuffer<std::uint32_t>& tile_state,
                                 bool keep_target) {
  ClEnv& env = cl_env();
  cl::Context& ctx = env.device.context();
  cl::CommandQueue& q = env.device.queue();
  ViewBuffers view;
  SceneBuffers scene;
  load_vertices(env, tris, scene, view, o);
  clr_ViewParams params = harness_view(o, scene.tri_count);
  SampleGrid grid = sample_grid(params);
  FeaturePlan plan;
  plan.phong = true;
  plan.programs.push_back({"setup.cl", {"CLR_HAS_PHONG"}, "test"});
  ClearPass clear(env.cache);
  SetupPass setup(env.cache, plan, false);
  BinPass bin(env.cache, o.bin_wide_tiles);
  RasterPass raster(env.cache, mode);
  std::size_t tiles = std::size_t(params.tiles_x) * params.tiles_y;
  HarnessResult r;
  r.pitch = grid.pitch;
  for (params.bin_capacity = std::uint32_t(tris.size() * 4 + 64);;) {
    FrameBufferSizes sizes;
    sizes.setup_tris = params.raster_capacity;
    sizes.bin_tri_ids = params.bin_capacity;
    sizes.max_view_tiles = tiles;
    sizes.vtx = view.vtx.capacity(); // as load_vertices filled it
    view.reserve(ctx, sizes, 1);
    Launcher l(q);
    view.select_view(0, 1);
    clear.u32(l, view.view_counters, sizeof(clr_Counters) / 4, 0);
    if (!keep_target) {
      if (mode == RasterMode::visibility)
        clear.u64(l, target.buffer(), grid.count(), CLR_KEY_CLEAR);
      else
        clear.u32(l, target.buffer(), grid.count(), mode == RasterMode::depth_only ? CLR_DEPTH_CLEAR : 0);
      // A cleared target: every tile holds only CLEAR.
      clear.u32(l, tile_state.buffer(), tiles, 0);
    }
    setup.enqueue(l, scene, view, params);
    bin.enqueue(l, clear, view, params);
    if (o.reverse_bin_order)
      reverse_tile_lists(l, view, tiles, params.bin_capacity);
    raster.enqueue(l, view, params, target.buffer(), grid.pitch, nullptr, &tile_state.buffer());
    l.collect();
    r.counters = view.counters.download(q, 1).front();
    if (r.counters.bin_entries > params.bin_capacity) {
      params.bin_capacity = r.counters.bin_entries;
      continue;
    }
    std::vector<std::uint64_t> raw = target.download(q, grid.count());
    if (mode == RasterMode::visibility) {
      r.keys = raw;
    } else {
      const std::uint32_t* p = reinterpret_cast<const std::uint32_t*>(raw.data());
      (mode == RasterMode::coverage_count ? r.counts : r.depth).assign(p, p + grid.count());
    }
    return r;
  }
}

HarnessResult run_raster(const std::vector<HarnessTri>& tris, RasterMode mode, const HarnessOptions& o) {
  cl::Context& ctx = cl_env().device.context();
  clr_ViewParams params = harness_view(o, std::uint32_t(tris.size()));
  DeviceBuffer<std::uint64_t> target("target");
  target.reserve(ctx, sample_grid(params).count());
  DeviceBuffer<std::uint32_t> tile_state("tile_state");
  tile_state.reserve(ctx, std::size_t(params.tiles_x) * params.tiles_y);
  if (!o.earlier.empty()) // a previous build of the map, into the same target and state
    raster_pass(o.earlier, mode, o, target, tile_state, false);
  return raster_pass(tris, mode, o, target, tile_state, !o.earlier.empty());
}

} // namespace clr::test
