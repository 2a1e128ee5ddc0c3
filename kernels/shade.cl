/* shade.cl - the shading equation per sample, from the visibility buffer.
 * Consumes vis (depth|id keys from raster.cl) and the shading inputs of
 * lib/shade_sample.clh; produces linear float colour in three planes (r, g, b)
 * of the padded sample grid. CLR_LANES samples of a row per work-item.
 */
#include "lib/shade_sample.clh"

__kernel void shade_samples(CLR_PARAMS(shade_samples)) {
  uint x0 = get_global_id(0) * CLR_LANES, y = get_global_id(1);
  if (x0 >= pitch)
    return;
  size_t offset = (size_t)y * pitch + x0;
  ulongL key = vloadL(0, vis + offset);
  intL background = convert_intL(key == (ulongL)CLR_KEY_CLEAR);
#if defined(CLR_AOV) && CLR_AOV != CLR_AOV_COLOR
  clr_v3 c = v3s(0.0f, 0.0f, 0.0f); /* AOVs are 0 where no surface is seen */
#else
  clr_v3 c = v3s(sp.background[0], sp.background[1], sp.background[2]);
#endif
  if (!clr_all(background)) {
    uintL low = convert_uintL(key & 0xffffffffUL);
    uintL tri = low & CLR_KEY_ID_MASK;
    intL back = (low & CLR_KEY_BACK_BIT) != 0u;
    /* Background lanes borrow a drawn lane's triangle so every gather is in range. */
    uint first = CLR_NO_TRIANGLE;
    uint t[CLR_LANES];
    vstoreL(select(tri, (uintL)CLR_NO_TRIANGLE, as_uintL(background)), 0, t);
    for (int k = 0; k < CLR_LANES && first == CLR_NO_TRIANGLE; ++k)
      first = t[k];
    tri = select(tri, (uintL)first, as_uintL(background));
    floatL z = depth_from_key_hi(convert_uintL(key >> 32), view.orthographic);
    floatL d = view_depth_from_z(z, view.orthographic);
    ShadeInputs in;
    CLR_SHADE_INPUTS_INIT(in, offset);
    shade_inputs_on(&in, tri);
    floatL alpha;
    clr_v3 lit = shade_block(tri, back, lane_sample_x(x0), (floatL)((float)y + 0.5f), d, &view, &sp, &in, &alpha);
    c = clr_any(background) ? v3_select(lit, c, background) : lit;
  }
  /* Streaming stores: nothing reads the colour in this frame's remaining
     passes but the output (or the next frame overwrites it), so the lines
     need not be read for ownership first (a third of the kernel's traffic).
     The sample grid's rows are whole CLR_LANES-sample blocks: 64-byte aligned. */
#if defined(__clang__)
  __builtin_nontemporal_store(c.x, (__global floatL*)(color + offset));
  __builtin_nontemporal_store(c.y, (__global floatL*)(color + plane_stride + offset));
  __builtin_nontemporal_store(c.z, (__global floatL*)(color + 2 * plane_stride + offset));
#else
  vstoreL(c.x, 0, color + offset);
  vstoreL(c.y, 0, color + plane_stride + offset);
  vstoreL(c.z, 0, color + 2 * plane_stride + offset);
#endif
}
