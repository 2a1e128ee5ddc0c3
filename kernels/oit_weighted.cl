/* oit_weighted.cl - transparency `weighted`: weighted blended order-independent
 * transparency (McGuire & Bavoil 2013), an approximation.
 * weighted_accumulate: one work-group per tile, one work-item per row, over
 * the transparent triangles: per sample sum(c * a * w), sum(a * w) and
 * prod(1 - a) (as a sum of log2), with w(z, a) = a * clamp(10 / (1e-5 +
 * (z/5)^2 + (z/200)^6), 1e-2, 3e3) (their eq. 7, z = view depth). Sums are
 * fixed point in 64-bit integers, so the result does not depend on triangle
 * order (bit for bit). weighted_composite: one work-item per sample,
 * c = sum(c a w) / sum(a w) * (1 - prod(1 - a)) + c_opaque * prod(1 - a).
 */
#include "lib/depth.clh"
#include "lib/raster_row.clh"
#include "lib/shade_sample.clh"

#define WB_ONE 1048576.0f /* 2^20: fixed-point scale */

CLR_INLINE float16 wb_weight(float16 z, float16 alpha) {
  float16 a = z * 0.2f, b = z * (1.0f / 200.0f);
  float16 b3 = b * b * b;
  return alpha * clamp(10.0f / (1e-5f + a * a + b3 * b3), 1e-2f, 3e3f);
}

__kernel void weighted_accumulate(CLR_PARAMS(weighted_accumulate)) {
  uint tile = get_group_id(0);
  int tx = (int)(tile % view.tiles_x), ty = (int)(tile / view.tiles_x);
  int y = (ty << CLR_TILE_H_LOG2) + (int)get_local_id(0);
  int x0 = tx << CLR_TILE_W_LOG2;
  long ys = sample_subpixel(y);
  long16 xs = row_sample_x(x0);
  size_t offset = (size_t)y * pitch + x0;
  uint16 opaque = convert_uint16(vload16(0, vis + offset) >> 32);
  float16 sx = lane_sample_x((uint)x0), sy = (float16)((float)y + 0.5f);
  long16 acc[CLR_WEIGHTED_CHANNELS] = {0, 0, 0, 0, 0};
  uint begin = tile_offsets[tile], end = min(tile_offsets[tile + 1], view.bin_capacity);
  for (uint i = begin; i < end; ++i) {
    prefetch_ahead(setup_tris, bin_tri_ids, i, end);
    __global const clr_RasterTri* t = setup_tris + bin_tri_ids[i];
    if (y < t->min_y || y > t->max_y)
      continue;
    float16 z = 0.0f;
    long16 cover = raster_row(t, x0, xs, ys, &z);
    if (!clr_any(cover))
      continue;
    long16 keep = cover & depth_within_far(z, &view) & convert_long16(depth_key_hi(z, view.orthographic) < opaque);
    if (!clr_any(keep))
      continue;
    uint16 tri = (uint16)t->tri_id;
    int16 back = (int16)((t->bias & CLR_RASTER_BACK) ? -1 : 0);
    ShadeInputs in;
    CLR_SHADE_INPUTS_INIT(in, offset, tri);
    float16 alpha;
    float16 d = view_depth_from_z(z, view.orthographic);
    clr_v3 c = shade_block(tri, back, sx, sy, d, &view, &sp, &in, &alpha);
    alpha = clamp(alpha, 0.0f, 1.0f);
    float16 w = wb_weight(d, alpha);
    float16 v[CLR_WEIGHTED_CHANNELS] = {c.x * w, c.y * w, c.z * w, w, fmax(log2(fmax(1.0f - alpha, 1e-30f)), -100.0f)};
    for (int k = 0; k < CLR_WEIGHTED_CHANNELS; ++k)
      acc[k] += select((long16)0, convert_long16_rte(v[k] * WB_ONE), keep);
  }
  for (int k = 0; k < CLR_WEIGHTED_CHANNELS; ++k)
    vstore16(acc[k], 0, accum + (size_t)k * plane_stride + offset);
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
