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
  ulong16 key = vload16(0, vis + offset);
  int16 background = convert_int16(key == (ulong16)CLR_KEY_CLEAR);
#if defined(CLR_AOV) && CLR_AOV != CLR_AOV_COLOR
  clr_v3 c = v3s(0.0f, 0.0f, 0.0f); /* AOVs are 0 where no surface is seen */
#else
  clr_v3 c = v3s(sp.background[0], sp.background[1], sp.background[2]);
#endif
  if (!clr_all(background)) {
    uint16 low = convert_uint16(key & 0xffffffffUL);
    uint16 tri = low & CLR_KEY_ID_MASK;
    int16 back = (low & CLR_KEY_BACK_BIT) != 0u;
    /* Background lanes borrow a drawn lane's triangle so every gather is in range. */
    uint first = CLR_NO_TRIANGLE;
    uint t[CLR_LANES];
    vstore16(select(tri, (uint16)CLR_NO_TRIANGLE, as_uint16(background)), 0, t);
    for (int k = 0; k < CLR_LANES && first == CLR_NO_TRIANGLE; ++k)
      first = t[k];
    tri = select(tri, (uint16)first, as_uint16(background));
    float16 z = depth_from_key_hi(convert_uint16(key >> 32), view.orthographic);
    float16 d = view_depth_from_z(z, view.orthographic);
    ShadeInputs in;
    CLR_SHADE_INPUTS_INIT(in, offset);
    shade_inputs_on(&in, tri);
    float16 alpha;
    clr_v3 lit = shade_block(tri, back, lane_sample_x(x0), (float16)((float)y + 0.5f), d, &view, &sp, &in, &alpha);
    c = clr_any(background) ? v3_select(lit, c, background) : lit;
  }
  /* Streaming stores: nothing reads the colour in this frame's remaining
     passes but the output (or the next frame overwrites it), so the lines
     need not be read for ownership first (a third of the kernel's traffic).
     The sample grid's rows are whole CLR_LANES-sample blocks: 64-byte aligned. */
#if defined(__clang__)
  __builtin_nontemporal_store(c.x, (__global float16*)(color + offset));
  __builtin_nontemporal_store(c.y, (__global float16*)(color + plane_stride + offset));
  __builtin_nontemporal_store(c.z, (__global float16*)(color + 2 * plane_stride + offset));
#else
  vstore16(c.x, 0, color + offset);
  vstore16(c.y, 0, color + plane_stride + offset);
  vstore16(c.z, 0, color + 2 * plane_stride + offset);
#endif
}
