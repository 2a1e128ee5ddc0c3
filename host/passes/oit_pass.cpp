#include "passes/oit_pass.hpp"

#include "passes/shade_pass.hpp"
#include "render/capacity_policy.hpp"

namespace clr {
namespace {

// The transparent view's tile lists and the opaque keys they are tested against.
kargs::transparent_tiles tile_args(const OitFrame& f) {
  return {.setup_tris = f.view.setup_tris,
          .view = f.params,
          .tile_offsets = f.view.bin_offsets,
          .bin_tri_ids = f.view.bin_tri_ids,
          .vis = f.shade.vis,
          .pitch = f.grid.pitch};
}

kargs::shade_inputs inputs(const OitFrame& f) {
  return shade_inputs(f.scene, f.view, f.shade, f.shadows, f.sp, f.grid);
}

// The per-tile kernels: one work-group per tile, one work-item per row part
// of `lanes` samples (they read their local id: the group is never resized).
void launch_tile_rows(Launcher& l, const std::string& stage, cl::Kernel& k, std::uint32_t lanes, const OitFrame& f) {
  std::size_t tiles = std::size_t(f.params.tiles_x) * f.params.tiles_y;
  std::size_t items = (std::size_t(1) << f.params.tile_h_log2) * (CLR_TILE_W / lanes);
  l.launch_fixed_group(stage, k, cl::NDRange(tiles * items), cl::NDRange(items));
}

// The per-sample kernels: one work-item per sample of the padded grid.
void launch_samples(Launcher& l, const std::string& stage, cl::Kernel& k, const OitFrame& f) {
  l.launch(stage, k, cl::NDRange(f.grid.pitch, f.grid.rows), cl::NDRange(launch::kPixelGroupX, 1));
}

} // namespace

OitPass::OitPass(ProgramCache& cache, const FeaturePlan& plan) : method_(plan.transparency) {
  switch (method_) {
  case Transparency::linked_list:
    insert_ = {cache, "oit_insert.cl", plan.program("oit_insert.cl").defines};
    resolve_ = {cache, "resolve.cl", plan.program("resolve.cl").defines};
    break;
  case Transparency::sorted:
    sort_ = {cache, "oit_sorted.cl", plan.program("oit_sorted.cl").defines};
    blend_ = {cache, "oit_sorted.cl", plan.program("oit_sorted.cl").defines};
    break;
  case Transparency::weighted:
    accumulate_ = {cache, "oit_weighted.cl", plan.program("oit_weighted.cl").defines};
    composite_ = {cache, "oit_weighted.cl", plan.program("oit_weighted.cl").defines};
    break;
  case Transparency::none:
    break;
  }
}

void OitPass::before_shade(Launcher& l, const OitFrame& f) {
  if (method_ == Transparency::linked_list) {
    launch_tile_rows(l, "transparency insert",
                     insert_.bind({.tiles = tile_args(f),
                                   .inputs = inputs(f),
                                   .heads = f.shade.oit_heads,
                                   .nodes = f.shade.oit_nodes,
                                   .node_capacity = f.node_capacity,
                                   .counters = f.view.view_counters}),
                     insert_.lanes(), f);
  } else if (method_ == Transparency::sorted) {
    std::size_t tiles = std::size_t(f.params.tiles_x) * f.params.tiles_y;
    l.launch("transparency sort",
             sort_.bind({.setup_tris = f.view.setup_tris,
                         .view = f.params,
                         .tile_offsets = f.view.bin_offsets,
                         .bin_tri_ids = f.view.bin_tri_ids}),
             cl::NDRange(tiles), cl::NDRange(launch::kTileSortGroup));
  } else if (method_ == Transparency::weighted) {
    launch_tile_rows(l, "transparency accumulate",
                     accumulate_.bind({.tiles = tile_args(f), .inputs = inputs(f), .accum = f.shade.oit_accum}),
                     accumulate_.lanes(), f);
  }
}

void OitPass::after_shade(Launcher& l, const OitFrame& f) {
  cl_uint planes = cl_uint(f.grid.count());
  if (method_ == Transparency::linked_list) {
    launch_samples(l, "transparency resolve",
                   resolve_.bind({.heads = f.shade.oit_heads,
                                  .nodes = f.shade.oit_nodes,
                                  .node_capacity = f.node_capacity,
                                  .pitch = f.grid.pitch,
                                  .rows = f.grid.rows,
                                  .color = f.shade.color,
                                  .plane_stride = planes,
                                  .counters = f.view.view_counters}),
                   f);
  } else if (method_ == Transparency::sorted) {
    launch_tile_rows(l, "transparency blend",
                     blend_.bind({.tiles = tile_args(f), .inputs = inputs(f), .color = f.shade.color}), blend_.lanes(),
                     f);
  } else if (method_ == Transparency::weighted) {
    launch_samples(l, "transparency composite",
                   composite_.bind({.accum = f.shade.oit_accum,
                                    .plane_stride = planes,
                                    .pitch = f.grid.pitch,
                                    .rows = f.grid.rows,
                                    .color = f.shade.color}),
                   f);
  }
}

} // namespace clr
