#include "passes/oit_pass.hpp"

#include "passes/shade_pass.hpp"

namespace clr {

OitPass::OitPass(ProgramCache& cache, const FeaturePlan& plan)
    : insert_(cache.kernel("oit_insert.cl", plan.program("oit_insert.cl").defines, "oit_insert")),
      resolve_(cache.kernel("resolve.cl", plan.program("resolve.cl").defines, "resolve_sort_blend")) {}

void OitPass::insert(Launcher& l, const SceneBuffers& scene, ShadeBuffers& shade,
                     const ShadowBuffers& shadows, ViewBuffers& view, const clr_ViewParams& params,
                     const clr_ShadeParams& sp, const SampleGrid& grid, std::uint32_t node_capacity) {
  set_args(insert_, view.setup_tris.buffer(), params, view.bin_offsets.buffer(), view.bin_tri_ids.buffer(),
           shade.vis.buffer(), cl_uint(grid.pitch));
  cl_uint next = ShadePass::bind_inputs(insert_, 6, scene, shade, shadows, sp, grid);
  set_args_from(insert_, next, shade.oit_heads.buffer(), shade.oit_nodes.buffer(), cl_uint(node_capacity),
                view.view_counters);
  std::size_t tiles = std::size_t(params.tiles_x) * params.tiles_y;
  l.launch("transparency insert", insert_, cl::NDRange(tiles * CLR_TILE_H), cl::NDRange(CLR_TILE_H));
}

void OitPass::resolve(Launcher& l, ShadeBuffers& shade, const SampleGrid& grid, std::uint32_t node_capacity) {
  set_args(resolve_, shade.oit_heads.buffer(), shade.oit_nodes.buffer(), cl_uint(node_capacity),
           cl_uint(grid.pitch), cl_uint(grid.rows), shade.color.buffer(), cl_uint(grid.count()));
  l.launch("transparency resolve", resolve_, cl::NDRange(grid.pitch, grid.rows), cl::NDRange(64, 1));
}

} // namespace clr
