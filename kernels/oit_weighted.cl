/* oit_weighted.cl - transparency `weighted`: weighted blended order-independent
 * transparency (McGuire & Bavoil 2013), an approximation.
 * weighted_accumulate: the tile walk of lib/transparent_tile.clh, summing per
 * sample sum(c * a * w), sum(a * w) and prod(1 - a) (as a sum of log2), with
 * w(z, a) = a * clamp(10 / (1e-5 + (z/5)^2 + (z/200)^6), 1e-2, 3e3) (their
 * eq. 7, z = view depth). Sums are
 * fixed point in 64-bit integers, so the result does not depend on triangle
 * order (bit for bit). weighted_composite: one work-item per sample,
 * c = sum(c a w) / sum(a w) * (1 - prod(1 - a)) + c_opaque * prod(1 - a).
 */
#include "lib/transparent_tile.clh"

#define WB_ONE 1048576.0f /* 2^20: fixed-point scale */

CLR_INLINE floatL wb_weight(floatL z, floatL alpha) {
  floatL a = z * 0.2f, b = z * (1.0f / 200.0f);
  floatL b3 = b * b * b;
  return alpha * clamp(10.0f / (1e-5f + a * a + b3 * b3), 1e-2f, 3e3f);
}

__kernel void weighted_accumulate(CLR_PARAMS(weighted_accumulate)) {
  TransparentRow row = transparent_row(tile_offsets, vis, pitch, &view);
  ShadeInputs in;
  CLR_SHADE_INPUTS_INIT(in, row.offset);
  longL acc[CLR_WEIGHTED_CHANNELS] = {0, 0, 0, 0, 0};
  TransparentFragments f;
  while (next_transparent(&row, setup_tris, bin_tri_ids, &view, &f)) {
    clr_v3 c = shade_transparent(&row, &f, &view, &sp, &in);
    floatL alpha = clamp(f.alpha, 0.0f, 1.0f);
    floatL w = wb_weight(view_depth_from_z(f.z, view.orthographic), alpha);
    floatL v[CLR_WEIGHTED_CHANNELS] = {c.x * w, c.y * w, c.z * w, w, fmax(log2(fmax(1.0f - alpha, 1e-30f)), -100.0f)};
    for (int k = 0; k < CLR_WEIGHTED_CHANNELS; ++k)
      acc[k] += select((longL)0, convert_longL_rte(v[k] * WB_ONE), convert_longL(f.keep));
  }
  for (int k = 0; k < CLR_WEIGHTED_CHANNELS; ++k)
    vstoreL(acc[k], 0, accum + (size_t)k * plane_stride + row.offset);
}

__kernel void weighted_composite(CLR_PARAMS(weighted_composite)) {
  uint x = get_global_id(0), y = get_global_id(1);
  if (x >= pitch || y >= rows)
    return;
  size_t s = (size_t)y * pitch + x;
  long aw = accum[3 * (size_t)plane_stride + s];
  if (aw == 0)
    return; /* no transparent fragment here */
  float reveal = exp2((float)accum[4 * (size_t)plane_stride + s] / WB_ONE);
  for (int k = 0; k < 3; ++k) {
    float avg = (float)accum[(size_t)k * plane_stride + s] / (float)aw;
    color[(size_t)k * plane_stride + s] = avg * (1.0f - reveal) + color[(size_t)k * plane_stride + s] * reveal;
  }
}
