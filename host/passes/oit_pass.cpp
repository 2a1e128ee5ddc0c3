#include "passes/oit_pass.hpp"

#include "passes/shade_pass.hpp"

namespace clr {

OitPass::OitPass(ProgramCache& cache, const FeaturePlan& plan) : method_(plan.transparency) {
  switch (method_) {
  case Transparency::linked_list:
    insert_ = cache.kernel("oit_insert.cl", plan.program("oit_insert.cl").defines, "oit_insert");
    resolve_ = cache.kernel("resolve.cl", plan.program("resolve.cl").defines, "resolve_sort_blend");
    break;
  case Transparency::sorted:
    sort_ = cache.kernel("oit_sorted.cl", plan.program("oit_sorted.cl").defines, "tile_sort");
    blend_ = cache.kernel("oit_sorted.cl", plan.program("oit_sorted.cl").defines, "sorted_blend");
    break;
  case Transparency::weighted:
    accumulate_ = cache.kernel("oit_weighted.cl", plan.program("oit_weighted.cl").defines, "weighted_accumulate");
    composite_ = cache.kernel("oit_weighted.cl", plan.program("oit_weighted.cl").defines, "weighted_composite");
    break;
  case Transparency::none:
    break;
  }
}

// The arguments every per-tile transparency kernel starts with, then the shading inputs.
void OitPass::set_tile_args(cl::Kernel& k, const OitFrame& f, cl_uint& next) {
  set_args(k, f.view.setup_tris.buffer(), f.params, f.view.bin_offsets.buffer(), f.view.bin_tri_ids.buffer(),
           f.shade.vis.buffer(), cl_uint(f.grid.pitch));
  next = ShadePass::bind_inputs(k, 6, f.scene, f.view, f.shade, f.shadows, f.sp, f.grid);
}

void OitPass::before_shade(Launcher& l, const OitFrame& f) {
  std::size_t tiles = std::size_t(f.params.tiles_x) * f.params.tiles_y;
  cl_uint next = 0;
  if (method_ == Transparency::linked_list) {
    set_tile_args(insert_, f, next);
    set_args_from(insert_, next, f.shade.oit_heads.buffer(), f.shade.oit_nodes.buffer(), cl_uint(f.node_capacity),
                  f.view.view_counters);
    l.launch_fixed_group("transparency insert", insert_, cl::NDRange(tiles * CLR_TILE_H), cl::NDRange(CLR_TILE_H));
  } else if (method_ == Transparency::sorted) {
    set_args(sort_, f.view.setup_tris.buffer(), f.params, f.view.bin_offsets.buffer(), f.view.bin_tri_ids.buffer());
    l.launch("transparency sort", sort_, cl::NDRange(tiles), cl::NDRange(16));
  } else if (method_ == Transparency::weighted) {
    set_tile_args(accumulate_, f, next);
    set_args_from(accumulate_, next, f.shade.oit_accum.buffer());
    l.launch_fixed_group("transparency accumulate", accumulate_, cl::NDRange(tiles * CLR_TILE_H),
                         cl::NDRange(CLR_TILE_H));
  }
}

void OitPass::after_shade(Launcher& l, const OitFrame& f) {
  std::size_t tiles = std::size_t(f.params.tiles_x) * f.params.tiles_y;
  cl_uint next = 0;
  if (method_ == Transparency::linked_list) {
    set_args(resolve_, f.shade.oit_heads.buffer(), f.shade.oit_nodes.buffer(), cl_uint(f.node_capacity),
             cl_uint(f.grid.pitch), cl_uint(f.grid.rows), f.shade.color.buffer(), cl_uint(f.grid.count()),
             f.view.view_counters);
    l.launch("transparency resolve", resolve_, cl::NDRange(f.grid.pitch, f.grid.rows), cl::NDRange(64, 1));
  } else if (method_ == Transparency::sorted) {
    set_tile_args(blend_, f, next);
    set_args_from(blend_, next, f.shade.color.buffer());
    l.launch_fixed_group("transparency blend", blend_, cl::NDRange(tiles * CLR_TILE_H), cl::NDRange(CLR_TILE_H));
  } else if (method_ == Transparency::weighted) {
    set_args(composite_, f.shade.oit_accum.buffer(), cl_uint(f.grid.count()), cl_uint(f.grid.pitch),
             cl_uint(f.grid.rows), f.shade.color.buffer());
    l.launch("transparency composite", composite_, cl::NDRange(f.grid.pitch, f.grid.rows), cl::NDRange(64, 1));
  }
}

} // namespace clr
