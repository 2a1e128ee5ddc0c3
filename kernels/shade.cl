/* shade.cl - the shading equation per sample, from the visibility buffer.
 * Consumes vis (depth|id keys from raster.cl), the clr_ShadeTri records and
 * colour-set planes from setup.cl, materials and lights; produces linear float
 * colour in three planes (r, g, b) of the padded sample grid. 16 samples of a
 * row per work-item. Phong samples evaluate the equation here; Gouraud and
 * flat samples interpolate the colour sets lit in vertex.cl. Positions come
 * from the depth in the key (no attribute fetch), normals from planes.
 */
#include "clr_shared.h"
#include "lib/depth.clh"
#include "lib/lighting.clh"

typedef struct ShadeInputs {
  __global const clr_ShadeTri* tris;
  __global const clr_Material* mats;
  __global const clr_Light* lights;
  __global const float* shade_colors;
} ShadeInputs;

/* View-space positions of the sample centres (x + 0.5, y + 0.5) at view depth d. */
inline clr_v3 sample_view_position(float16 sx, float16 sy, float16 d, const clr_ViewParams* view) {
  float16 ndc_x = sx * (2.0f / (float)view->width) - 1.0f;
  float16 ndc_y = 1.0f - sy * (2.0f / (float)view->height);
  float16 scale = view->orthographic ? (float16)1.0f : d;
  return v3(ndc_x * scale / view->proj_x, ndc_y * scale / view->proj_y, -d);
}

/* Evaluates plane P[0..2] (relative to the triangle's reference point) per lane. */
#define PLANE_EVAL(T, I, P, K, DX, DY)                                                             \
  mad(CLR_GATHER16(T, I, P[K]), DX, mad(CLR_GATHER16(T, I, P[K + 1]), DY, CLR_GATHER16(T, I, P[K + 2])))

/* Unit shading normal: the interpolated vertex normal, the face normal where
 * that is degenerate (zero or NaN), flipped for back faces. */
inline clr_v3 shading_normal(__global const clr_ShadeTri* T, uint16 tri, float16 dx, float16 dy,
                             int16 back) {
  clr_v3 n = v3(PLANE_EVAL(T, tri, n_plane, 0, dx, dy), PLANE_EVAL(T, tri, n_plane, 3, dx, dy),
                PLANE_EVAL(T, tri, n_plane, 6, dx, dy));
  float16 len2 = v3_dot(n, n);
  int16 bad = !(len2 > (float16)1e-30f); /* also catches NaN */
  clr_v3 face = v3(CLR_GATHER16(T, tri, face_n[0]), CLR_GATHER16(T, tri, face_n[1]),
                   CLR_GATHER16(T, tri, face_n[2]));
  n = v3_select(v3_scale(n, rsqrt(len2)), face, bad);
  return v3_select(n, v3_neg(n), back);
}

#if defined(CLR_HAS_GOURAUD) || defined(CLR_HAS_FLAT)
/* Colour set s of Gouraud/flat triangles: plane value, times d for the
 * perspective-correct Gouraud planes (they hold colour/w). */
inline clr_v3 color_set(__global const float* colors, uint16 tri, int s, float16 dx, float16 dy,
                        float16 scale) {
  uint16 base = tri * (uint)(CLR_COLOR_SETS * CLR_COLOR_SET_FLOATS) + (uint)(s * CLR_COLOR_SET_FLOATS);
  float16 c[3];
  for (int k = 0; k < 3; ++k) {
    uint16 o = base + (uint)(3 * k);
    c[k] = mad(CLR_GATHER16_ARRAY(colors, o), dx,
               mad(CLR_GATHER16_ARRAY(colors, o + 1u), dy, CLR_GATHER16_ARRAY(colors, o + 2u)));
  }
  return v3_scale(v3(c[0], c[1], c[2]), scale);
}
#endif

inline clr_v3 shade_block(uint16 tri, float16 sx, float16 sy, float16 d, const clr_ViewParams* view,
                          const clr_ShadeParams* sp, const ShadeInputs* in) {
  __global const clr_ShadeTri* T = in->tris;
  float16 dx = sx - CLR_GATHER16(T, tri, ref_x), dy = sy - CLR_GATHER16(T, tri, ref_y);
  uint16 flags = CLR_GATHER16_U(T, tri, flags);
  uint16 shading = (flags >> CLR_TRI_SHADING_SHIFT) & CLR_TRI_SHADING_MASK;
  clr_v3 color = v3s(0.0f, 0.0f, 0.0f);
#ifdef CLR_HAS_PHONG
  int16 phong = shading == (uint16)CLR_SHADING_PHONG;
  if (any(phong)) {
    clr_v3 p = sample_view_position(sx, sy, d, view);
    clr_v3 n = shading_normal(T, tri, dx, dy, (flags & CLR_TRI_BACK_FACE) != 0);
    clr_v3 v = clr_view_vector(p, view->orthographic);
    clr_Mat16 m = clr_material_gather(in->mats, CLR_GATHER16_U(T, tri, material));
    clr_v3 c = v3_add(clr_ambient_emissive(&m, sp), clr_light_sum(in->lights, sp, -1, p, n, v, &m));
    color = v3_select(color, c, phong);
  }
#endif
#if defined(CLR_HAS_GOURAUD) || defined(CLR_HAS_FLAT)
  int16 interp = shading != (uint16)CLR_SHADING_PHONG;
  if (any(interp)) {
    float16 scale = select((float16)1.0f, d, shading == (uint16)CLR_SHADING_GOURAUD);
    clr_v3 c = color_set(in->shade_colors, tri, 0, dx, dy, scale);
    color = v3_select(color, c, interp);
  }
#endif
  return color;
}

__kernel void shade_samples(__global const ulong* vis, uint pitch, clr_ViewParams view,
                            clr_ShadeParams sp, __global const clr_ShadeTri* shade_tris,
                            __global const clr_Material* mats, __global const clr_Light* lights,
                            __global const float* shade_colors, __global float* color,
                            uint plane_stride) {
  uint x0 = get_global_id(0) * 16, y = get_global_id(1);
  if (x0 >= pitch)
    return;
  size_t offset = (size_t)y * pitch + x0;
  ulong16 key = vload16(0, vis + offset);
  int16 background = convert_int16(key == (ulong16)CLR_KEY_CLEAR);
  clr_v3 c = v3s(sp.background[0], sp.background[1], sp.background[2]);
  if (!all(background)) {
    uint16 tri = convert_uint16(key & 0xffffffffUL);
    /* Background lanes borrow a drawn lane's triangle so every gather is in range. */
    uint first = CLR_NO_TRIANGLE;
    uint t[16];
    vstore16(tri, 0, t);
    for (int k = 0; k < 16 && first == CLR_NO_TRIANGLE; ++k)
      first = t[k];
    tri = select(tri, (uint16)first, as_uint16(background));
    float16 z = depth_from_key_hi(convert_uint16(key >> 32), view.orthographic);
    float16 d = view_depth_from_z(z, view.orthographic);
    float16 sx = convert_float16((int16)x0 + (int16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15)) + 0.5f;
    float16 sy = (float16)((float)y + 0.5f);
    ShadeInputs in = {shade_tris, mats, lights, shade_colors};
    clr_v3 lit = shade_block(tri, sx, sy, d, &view, &sp, &in);
    c = v3_select(lit, c, background);
  }
  vstore16(c.x, 0, color + offset);
  vstore16(c.y, 0, color + plane_stride + offset);
  vstore16(c.z, 0, color + 2 * plane_stride + offset);
}
