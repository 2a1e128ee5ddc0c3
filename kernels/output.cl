/* output.cl - from the sample grid to the written image.
 * Consumes the three colour planes (padded sample grid, `pitch` samples per
 * row); averages each pixel's s x s samples (box filter, s = 1, 2 or 4 per
 * axis) and writes either RGB8 (PNG: round(255 * clamp(c, 0, 1)), optional
 * sRGB curve) or float RGB (EXR). One work-item per output pixel, or, with
 * one sample per pixel (no filter), CLR_LANES pixels per work-item in vector lanes.
 */
#include "clr_shared.h"

/* Mean of the pixel's s x s samples, summed pairwise (a tree): exact for a
 * pixel whose samples are all equal, so uniform regions (the background) keep
 * their value bit for bit under supersampling. */
CLR_INLINE float3 box_filter(__global const float* color, uint plane_stride, uint pitch, uint x, uint y,
                             uint samples_log2) {
  uint s = 1u << samples_log2, n = s * s;
  float3 v[16];
  for (uint j = 0; j < s; ++j) {
    size_t row = (size_t)((y << samples_log2) + j) * pitch + (x << samples_log2);
    for (uint i = 0; i < s; ++i)
      v[j * s + i] = (float3)(color[row + i], color[plane_stride + row + i], color[2 * plane_stride + row + i]);
  }
  for (uint width = n / 2; width >= 1; width /= 2)
    for (uint i = 0; i < width; ++i)
      v[i] = v[2 * i] + v[2 * i + 1];
  return v[0] / (float)n;
}

CLR_INLINE float srgb_encode(float c) {
  return c <= 0.0031308f ? 12.92f * c : 1.055f * pow(c, 1.0f / 2.4f) - 0.055f;
}

__kernel void output_rgb8(CLR_PARAMS(output_rgb8)) {
  uint x = get_global_id(0), y = get_global_id(1);
  if (x >= width || y >= height)
    return;
  float3 c = clamp(box_filter(color, plane_stride, pitch, x, y, samples_log2), 0.0f, 1.0f);
  if (srgb)
    c = (float3)(srgb_encode(c.x), srgb_encode(c.y), srgb_encode(c.z));
  uint3 q = convert_uint3_rte(c * 255.0f);
  vstore3((uchar3)((uchar)q.x, (uchar)q.y, (uchar)q.z), (size_t)y * width + x, out);
}

__kernel void output_float(CLR_PARAMS(output_float)) {
  uint x = get_global_id(0), y = get_global_id(1);
  if (x >= width || y >= height)
    return;
  float3 c = box_filter(color, plane_stride, pitch, x, y, samples_log2);
  vstore3(c, (size_t)y * width + x, out);
}

CLR_INLINE floatL srgb_encode_lanes(floatL c) {
  return select(1.055f * exp2(log2(fmax(c, 1e-30f)) * (1.0f / 2.4f)) - 0.055f, 12.92f * c, c <= (floatL)0.0031308f);
}

/* The row's pixels x0.. (at most CLR_LANES, within the width) from the
 * plane arrays R, G, B into the interleaved RGB image OUT. */
#define STORE_RGB_ROW(OUT, R, G, B)                                                                                    \
  do {                                                                                                                 \
    uint n = min((uint)CLR_LANES, width - x0);                                                                         \
    size_t at = 3 * ((size_t)y * width + x0);                                                                          \
    for (uint i = 0; i < n; ++i) {                                                                                     \
      (OUT)[at + 3 * i] = (R)[i];                                                                                      \
      (OUT)[at + 3 * i + 1] = (G)[i];                                                                                  \
      (OUT)[at + 3 * i + 2] = (B)[i];                                                                                  \
    }                                                                                                                  \
  } while (0)

/* One sample per pixel: CLR_LANES pixels of a row per work-item. */
__kernel void output_rgb8_row(CLR_PARAMS(output_rgb8_row)) {
  uint x0 = get_global_id(0) * CLR_LANES, y = get_global_id(1);
  if (x0 >= width || y >= height)
    return;
  size_t in = (size_t)y * pitch + x0;
  floatL c[3];
  for (int k = 0; k < 3; ++k) {
    c[k] = clamp(vloadL(0, color + k * (size_t)plane_stride + in), 0.0f, 1.0f);
    if (srgb)
      c[k] = srgb_encode_lanes(c[k]);
  }
  ucharL r = convert_ucharL_sat_rte(c[0] * 255.0f), g = convert_ucharL_sat_rte(c[1] * 255.0f),
         b = convert_ucharL_sat_rte(c[2] * 255.0f);
  uchar rr[CLR_LANES], gg[CLR_LANES], bb[CLR_LANES];
  vstoreL(r, 0, rr);
  vstoreL(g, 0, gg);
  vstoreL(b, 0, bb);
  STORE_RGB_ROW(out, rr, gg, bb);
}

__kernel void output_float_row(CLR_PARAMS(output_float_row)) {
  uint x0 = get_global_id(0) * CLR_LANES, y = get_global_id(1);
  if (x0 >= width || y >= height)
    return;
  size_t in = (size_t)y * pitch + x0;
  float r[CLR_LANES], g[CLR_LANES], b[CLR_LANES];
  vstoreL(vloadL(0, color + in), 0, r);
  vstoreL(vloadL(0, color + plane_stride + in), 0, g);
  vstoreL(vloadL(0, color + 2 * (size_t)plane_stride + in), 0, b);
  STORE_RGB_ROW(out, r, g, b);
}
