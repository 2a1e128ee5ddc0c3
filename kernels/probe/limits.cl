/* limits.cl - micro-kernels that measure this machine's limits for the
 * roofline table in docs/performance.md (bench/limits.cpp runs them as
 * `clraster_limits`; bench/roofline.py compares each pipeline stage with them).
 * Not used by the renderer. Shapes follow ../shared/docs/pocl-notes.md:
 *   copy4            memory bandwidth: one float4 per work-item (section 2)
 *   phong16          Blinn-Phong, 16 pixels per work-item in float16 lanes,
 *                    `nlights` point lights, integer exponent by squaring (section 4)
 *   phong16_powr     the same with the renderer's exp2/log2 polynomial x^ns
 *                    (lib/fastmath.clh) instead of squaring: the cost of a
 *                    per-material real exponent
 *   atom_add64 / atom_min64 / atomic_add32   one atomic per work-item on its own
 *                    address (section 3, "own address")
 *   raster32 / raster64   one work-item = one 16-sample tile row, a work-group =
 *                    one 16x16 tile; every work-item tests the same `ntris`
 *                    triangles: exact integer edge functions with the top-left
 *                    bias, interpolated depth, 64-bit depth|id key kept per lane
 *                    in registers (section 5, "float16 lanes"; the renderer's
 *                    lib/raster_row.clh in 32-bit and 64-bit lanes)
 *   empty            launch overhead of one queued kernel
 */
#include "clr_shared.h" /* the renderer's kernel prelude: -Wpsabi handled as there */
#pragma OPENCL EXTENSION cl_khr_int64_base_atomics : enable
#pragma OPENCL EXTENSION cl_khr_int64_extended_atomics : enable

__kernel void copy4(__global const float4* src, __global float4* dst) {
  size_t i = get_global_id(0);
  dst[i] = src[i];
}

__kernel void empty(__global uint* out) {
  if (get_global_id(0) == 0xFFFFFFFFu)
    out[0] = 1u;
}

/* ---- Phong ------------------------------------------------------------- */

#define LANES16 ((float16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15))

/* b^e for an integer e >= 0 by repeated squaring (0^0 = 1). */
inline float16 pow_int16(float16 b, int e) {
  float16 r = (float16)1.0f;
  for (; e > 0; e >>= 1) {
    if (e & 1)
      r *= b;
    b *= b;
  }
  return r;
}

/* log2/exp2 in plain float16 arithmetic, the same polynomials as lib/fastmath.clh. */
inline float16 probe_log2(float16 x) {
  int16 bits = as_int16(x);
  int16 e = ((bits >> 23) & 0xff) - 127;
  float16 m = as_float16((bits & 0x007fffff) | 0x3f800000);
  int16 big = m > (float16)1.41421356f;
  m = select(m, m * 0.5f, big);
  e = e + (big & 1);
  float16 f = m - 1.0f;
  float16 z = f * f;
  float16 p = (float16)7.0376836292e-2f;
  p = mad(p, f, (float16)-1.1514610310e-1f);
  p = mad(p, f, (float16)1.1676998740e-1f);
  p = mad(p, f, (float16)-1.2420140846e-1f);
  p = mad(p, f, (float16)1.4249322787e-1f);
  p = mad(p, f, (float16)-1.6668057665e-1f);
  p = mad(p, f, (float16)2.0000714765e-1f);
  p = mad(p, f, (float16)-2.4999993993e-1f);
  p = mad(p, f, (float16)3.3333331174e-1f);
  float16 ln1pf = f + z * (f * p - 0.5f);
  return mad(ln1pf, (float16)1.44269504089f, convert_float16(e));
}

inline float16 probe_exp2(float16 y) {
  float16 yc = fmax(y, (float16)-126.0f);
  float16 fi = floor(yc);
  float16 f = yc - fi;
  float16 p = (float16)2.1690609178e-4f;
  p = mad(p, f, (float16)1.2443081506e-3f);
  p = mad(p, f, (float16)9.6784725547e-3f);
  p = mad(p, f, (float16)5.5483524724e-2f);
  p = mad(p, f, (float16)2.4022979581e-1f);
  p = mad(p, f, (float16)6.9314698706e-1f);
  p = mad(p, f, (float16)1.0f);
  int16 e = convert_int16(fi) + 127;
  return select(p * as_float16(e << 23), (float16)0.0f, y < (float16)-126.0f);
}

/* The squaring variant's exponent is a compile-time constant (-DPROBE_NS=n,
 * default 32), so the loop unrolls into log2(n) multiplies: the ideal case. */
#ifndef PROBE_NS
#define PROBE_NS 32
#endif
inline float16 spec_term(float16 ndh, int ns) {
#ifdef PROBE_POWR
  float16 r = probe_exp2((float)ns * probe_log2(fmax(ndh, (float16)1e-30f)));
  return select(r, (float16)0.0f, ndh <= (float16)0.0f);
#else
  (void)ns;
  return pow_int16(ndh, PROBE_NS);
#endif
}

/* Procedural position/normal/albedo per pixel (a sphere cap in front of the
 * eye), `nlights` point lights (lights[2i] = position, lights[2i+1] = colour),
 * diffuse + Blinn specular with inverse-square-like fall-off; RGBA8 out.
 * Pixels per second = W*H / time. */
inline void phong16_body(__global uint* out, int W, int H, __constant float4* lights, int nlights, int ns) {
  int x0 = (int)get_global_id(0) * 16, y = (int)get_global_id(1);
  if (x0 >= W || y >= H)
    return;
  float16 xs = LANES16 + (float)x0;
  float16 u = (xs + 0.5f) / (float)W * 2.0f - 1.0f;
  float v = ((float)y + 0.5f) / (float)H * 2.0f - 1.0f;
  float16 r2 = u * u + v * v;
  float16 z = sqrt(fmax(1.0f - r2, (float16)0.0f)) + 0.2f;
  float16 inv = rsqrt(u * u + v * v + z * z);
  float16 nx = u * inv, ny = v * inv, nz = z * inv;
  float16 px = u * 4.0f, py = (float16)(v * 2.25f), pz = -5.0f + z;
  float16 ar = (float16)0.8f, ag = 0.5f + 0.3f * u, ab = (float16)(0.4f + 0.2f * v);
  float16 vx = -px, vy = -py, vz = -pz;
  float16 vi = rsqrt(vx * vx + vy * vy + vz * vz);
  vx *= vi;
  vy *= vi;
  vz *= vi;
  float16 cr = ar * 0.05f, cg = ag * 0.05f, cb = ab * 0.05f;
  for (int i = 0; i < nlights; i++) {
    float4 lp = lights[2 * i], lc = lights[2 * i + 1];
    float16 lx = lp.x - px, ly = lp.y - py, lz = lp.z - pz;
    float16 d2 = lx * lx + ly * ly + lz * lz;
    float16 li = rsqrt(d2);
    lx *= li;
    ly *= li;
    lz *= li;
    float16 ndl = nx * lx + ny * ly + nz * lz;
    float16 hx = lx + vx, hy = ly + vy, hz = lz + vz;
    float16 hi = rsqrt(hx * hx + hy * hy + hz * hz);
    float16 ndh = fmax((nx * hx + ny * hy + nz * hz) * hi, (float16)0.0f);
    float16 spec = select(spec_term(ndh, ns), (float16)0.0f, ndl <= 0.0f);
    float16 att = 1.0f / (1.0f + 0.05f * d2);
    ndl = fmax(ndl, (float16)0.0f);
    cr += lc.x * (ar * ndl + 0.5f * spec) * att;
    cg += lc.y * (ag * ndl + 0.5f * spec) * att;
    cb += lc.z * (ab * ndl + 0.5f * spec) * att;
  }
  /* clamp, +0.5, truncate: round to nearest without convert_uint16_sat_rte,
   * which made this kernel 15% slower here */
  uint16 r = convert_uint16(mad(clamp(cr, 0.0f, 1.0f), 255.0f, 0.5f));
  uint16 g = convert_uint16(mad(clamp(cg, 0.0f, 1.0f), 255.0f, 0.5f));
  uint16 b = convert_uint16(mad(clamp(cb, 0.0f, 1.0f), 255.0f, 0.5f));
  uint16 pix = r | (g << 8) | (b << 16) | (uint16)0xff000000u;
  if (x0 + 16 <= W)
    vstore16(pix, 0, out + (size_t)y * W + x0);
}

__kernel void phong16(__global uint* out, int W, int H, __constant float4* lights, int nlights, int ns) {
  phong16_body(out, W, H, lights, nlights, ns);
}

/* ---- atomics: one per work-item, each on its own address ---------------- */

__kernel void atom_add64(volatile __global ulong* a) {
  size_t i = get_global_id(0);
  atom_add(a + i, (ulong)1);
}

__kernel void atom_min64(volatile __global ulong* a) {
  size_t i = get_global_id(0);
  atom_min(a + i, (ulong)i * 0x9E3779B97F4A7C15UL);
}

__kernel void atomic_add32(volatile __global uint* a) {
  size_t i = get_global_id(0);
  atomic_add(a + i, 1u);
}

/* ---- raster: edge tests in 16 lanes ------------------------------------- */

/* Triangle record, 16 ints: a[3], b[3], c[3] (edge E_i = a_i x + b_i y + c_i
 * in subpixel units, x/y = 256 * (sample index + 0.5)), bias (top-left bits),
 * z[3] (float bits), inv_area (float bits), id, pad. */
#define TRI_INTS 16

/* Sample x / y in 1/256 subpixels: centre of sample k. */
inline int subpx(int k) {
  return (k << 8) + 128;
}

/* The depth|id key of triangle T at the lanes, from their edge values. */
CLR_INLINE ulong16 probe_key(__global const int* T, float16 e0, float16 e1, float16 e2) {
  float16 z = e0 * as_float(T[10]);
  z = mad(e1, (float16)as_float(T[11]), z);
  z = mad(e2, (float16)as_float(T[12]), z);
  z *= as_float(T[13]);
  return upsample(as_uint16(z), (uint16)(uint)T[14]);
}

/* 32-bit lanes: E at the row's first sample in 64 bits, then lane steps a*256*k
 * (the renderer's CLR_RASTER_SMALL path). Tests per second = tiles * 256 * ntris / time. */
__kernel void raster32(__global const int* tris, int ntris, __global ulong* out, int tiles_x) {
  int tile = get_group_id(0);
  int row = get_local_id(0);
  int x0 = (tile % tiles_x) * 16, y0 = (tile / tiles_x) * 16;
  long xs = subpx(x0), ys = subpx(y0 + row);
  int16 step = convert_int16(LANES16) * 256;
  ulong16 best = (ulong16)0xFFFFFFFFFFFFFFFFUL;
  for (int t = 0; t < ntris; ++t) {
    __global const int* T = tris + t * TRI_INTS;
    int bias = T[9];
    int16 e0 = (int16)(int)((long)T[0] * xs + (long)T[3] * ys + (long)T[6]) + step * T[0];
    int16 e1 = (int16)(int)((long)T[1] * xs + (long)T[4] * ys + (long)T[7]) + step * T[1];
    int16 e2 = (int16)(int)((long)T[2] * xs + (long)T[5] * ys + (long)T[8]) + step * T[2];
    int16 m = (e0 >= (int16)(bias & 1)) & (e1 >= (int16)((bias >> 1) & 1)) & (e2 >= (int16)((bias >> 2) & 1));
    ulong16 key = probe_key(T, convert_float16(e0), convert_float16(e1), convert_float16(e2));
    best = select(best, min(best, key), convert_long16(m));
  }
  vstore16(best, 0, out + ((size_t)tile * 16 + row) * 16);
}

/* The same in 64-bit lanes (the renderer's path for triangles wider than 96 samples). */
__kernel void raster64(__global const int* tris, int ntris, __global ulong* out, int tiles_x) {
  int tile = get_group_id(0);
  int row = get_local_id(0);
  int x0 = (tile % tiles_x) * 16, y0 = (tile / tiles_x) * 16;
  long16 xs = (long16)subpx(x0) + convert_long16(LANES16) * 256;
  long ys = subpx(y0 + row);
  ulong16 best = (ulong16)0xFFFFFFFFFFFFFFFFUL;
  for (int t = 0; t < ntris; ++t) {
    __global const int* T = tris + t * TRI_INTS;
    int bias = T[9];
    long16 e0 = (long16)T[0] * xs + ((long)T[3] * ys + (long)T[6]);
    long16 e1 = (long16)T[1] * xs + ((long)T[4] * ys + (long)T[7]);
    long16 e2 = (long16)T[2] * xs + ((long)T[5] * ys + (long)T[8]);
    long16 m = (e0 >= (long16)(bias & 1)) & (e1 >= (long16)((bias >> 1) & 1)) & (e2 >= (long16)((bias >> 2) & 1));
    ulong16 key = probe_key(T, convert_float16(e0), convert_float16(e1), convert_float16(e2));
    best = select(best, min(best, key), m);
  }
  vstore16(best, 0, out + ((size_t)tile * 16 + row) * 16);
}
