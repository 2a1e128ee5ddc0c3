/* alpha_mask_probe.cl - test probe (tests/kernels/test_alpha_mask.cpp): the
 * alpha test of lib/alpha_mask.clh for one triangle over a grid of sample
 * centres, as raster.cl runs it per row. Not used by the renderer.
 * Built with -DCLR_ALPHA_MASK -DCLR_HAS_TEXTURES.
 */
#include "lib/alpha_mask.clh"

/* keep[y * width + x] = 1 where sample (x + 0.5, y + 0.5) passes the test on
 * triangle `tri`; one row of CLR_LANES samples per work-item (width a multiple). */
__kernel void alpha_mask_probe(CLR_PARAMS(alpha_mask_inputs), uint tri, uint width, __global int* keep) {
  uint x0 = get_global_id(0) * CLR_LANES, y = get_global_id(1);
  AlphaMaskInputs in = {mask_tris, mask_vtx, mask_vtx_stride, mask_tri_material,
                        mask_mats, mask_uvs, mask_mat_maps,   {mask_textures, mask_tex_levels, mask_tex_texels}};
  AlphaMaskTri m = alpha_mask_tri(&in, tri);
  longL k = (longL)(-1L);
  if (m.cutoff > 0.0f)
    k = alpha_mask_keep(&in, &m, convert_floatL((intL)x0 + CLR_LANE_INDEX) + 0.5f, (float)y + 0.5f);
  vstoreL(-convert_intL(k), 0, keep + (size_t)y * width + x0);
}
