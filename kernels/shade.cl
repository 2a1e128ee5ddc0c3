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

#ifdef CLR_HAS_SHADOW_MAP
#include "lib/shadow_lookup.clh"
#endif

typedef struct ShadeInputs {
#ifdef CLR_HAS_SHADOWS
  __global const clr_ShadowLight* shadow_lights;
  __global const clr_ShadowView* shadow_views;
  __global const uint* shadow_maps;
#endif
#ifdef CLR_HAS_SHADOW_VOLUME
  __global const int* volume_stencil; /* per volume slot, per sample: z-fail count */
  size_t sample_offset, stencil_stride;
#endif
#ifdef CLR_HAS_PLANAR_SHADOW
  uint16 planar_bits;   /* this row's planar_mask: bit k set = covered by slot k's projected casters */
  uint16 receiver_bits; /* bit k set = the sample's object lies in slot k's plane */
#endif
  __global const clr_ShadeTri* tris;
  __global const clr_Material* mats;
  __global const clr_Light* lights;
  __global const float* shade_colors;
  __global const float* shade_positions; /* screen-linear mode: position planes */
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

/* Lanes whose attributes interpolate linearly in screen space
 * (perspective_correct: false), except clipped triangles (flagged). */
inline int16 screen_linear_lanes(uint16 flags) {
#ifdef CLR_SCREEN_LINEAR
  return (flags & CLR_TRI_PERSPECTIVE) == 0;
#else
  return (int16)0;
#endif
}

/* View-space position of the surface at the samples: from the depth in the key
 * (exact), or from screen-linear position planes. */
inline clr_v3 surface_position(uint16 tri, float16 sx, float16 sy, float16 dx, float16 dy, float16 d,
                               int16 linear, const clr_ViewParams* view, const ShadeInputs* in) {
  clr_v3 p = sample_view_position(sx, sy, d, view);
#ifdef CLR_SCREEN_LINEAR
  if (any(linear)) {
    __global const float* P = in->shade_positions;
    uint16 b = tri * 9u;
    clr_v3 q = v3(mad(CLR_GATHER16_ARRAY(P, b), dx, mad(CLR_GATHER16_ARRAY(P, b + 1u), dy, CLR_GATHER16_ARRAY(P, b + 2u))),
                  mad(CLR_GATHER16_ARRAY(P, b + 3u), dx, mad(CLR_GATHER16_ARRAY(P, b + 4u), dy, CLR_GATHER16_ARRAY(P, b + 5u))),
                  mad(CLR_GATHER16_ARRAY(P, b + 6u), dx, mad(CLR_GATHER16_ARRAY(P, b + 7u), dy, CLR_GATHER16_ARRAY(P, b + 8u))));
    p = v3_select(p, q, linear);
  }
#endif
  return p;
}

#ifdef CLR_HAS_SHADOWS
/* Visibility of shadow slot `slot` at the samples (docs: lib/shadow_lookup.clh). */
inline float16 slot_visibility(uint slot, clr_v3 p, clr_v3 n, const ShadeInputs* in) {
  uint method = in->shadow_lights[slot].method;
#ifdef CLR_HAS_SHADOW_MAP
  if (method == CLR_SHADOW_MAP) {
    ShadowInputs si = {in->shadow_lights, in->shadow_views, in->shadow_maps};
    return shadow_map_visibility(slot, p, n, &si);
  }
#endif
#ifdef CLR_HAS_SHADOW_VOLUME
  if (method == CLR_SHADOW_VOLUME) {
    __global const int* plane = in->volume_stencil + in->shadow_lights[slot].method_index * in->stencil_stride;
    return select((float16)1.0f, (float16)0.0f, vload16(0, plane + in->sample_offset) != 0);
  }
#endif
#ifdef CLR_HAS_PLANAR_SHADOW
  if (method == CLR_SHADOW_PLANAR) {
    uint bit = in->shadow_lights[slot].method_index;
    int16 shadowed = ((in->planar_bits & in->receiver_bits) >> bit & 1u) != 0;
    return select((float16)1.0f, (float16)0.0f, shadowed);
  }
#endif
  return (float16)1.0f;
}
#endif

#if defined(CLR_AOV) && (CLR_AOV == CLR_AOV_NORMAL || CLR_AOV == CLR_AOV_DEPTH ||             \
                         CLR_AOV == CLR_AOV_ALBEDO || CLR_AOV == CLR_AOV_SHADOW ||             \
                         CLR_AOV == CLR_AOV_TRIANGLE_ID)
#define CLR_GEOMETRIC_AOV 1
/* The AOVs that are not a term of the equation (docs/aov.md). */
inline clr_v3 geometric_aov(uint16 tri, float16 sx, float16 sy, float16 dx, float16 dy, float16 d,
                            uint16 flags, uint16 shading, const clr_ViewParams* view,
                            const clr_ShadeParams* sp, const ShadeInputs* in) {
  __global const clr_ShadeTri* T = in->tris;
  int16 back = (flags & CLR_TRI_BACK_FACE) != 0;
#if CLR_AOV == CLR_AOV_NORMAL
  clr_v3 face = v3(CLR_GATHER16(T, tri, face_n[0]), CLR_GATHER16(T, tri, face_n[1]),
                   CLR_GATHER16(T, tri, face_n[2]));
  clr_v3 n = v3_select(shading_normal(T, tri, dx, dy, back), v3_select(face, v3_neg(face), back),
                       shading == (uint16)CLR_SHADING_FLAT);
  return v3_mad(n, (float16)0.5f, v3s(0.5f, 0.5f, 0.5f));
#elif CLR_AOV == CLR_AOV_DEPTH
  return v3(d, d, d);
#elif CLR_AOV == CLR_AOV_ALBEDO
  clr_Mat16 m = clr_material_gather(in->mats, CLR_GATHER16_U(T, tri, material));
  return m.kd;
#elif CLR_AOV == CLR_AOV_SHADOW
  float16 vis = 1.0f;
#ifdef CLR_HAS_SHADOWS
  if (sp->aov_shadow_count) {
    clr_v3 p = sample_view_position(sx, sy, d, view);
    clr_v3 n = v3(CLR_GATHER16(T, tri, face_n[0]), CLR_GATHER16(T, tri, face_n[1]),
                  CLR_GATHER16(T, tri, face_n[2]));
    vis = 0.0f;
    for (uint k = 0; k < sp->aov_shadow_count; ++k)
      vis += slot_visibility(sp->aov_shadow_first + k, p, n, in);
    vis /= (float)sp->aov_shadow_count;
  }
#endif
  return v3(vis, vis, vis);
#else
  uint16 code = tri + 1u;
  return v3(convert_float16(code & 255u) / 255.0f, convert_float16((code >> 8) & 255u) / 255.0f,
            convert_float16((code >> 16) & 255u) / 255.0f);
#endif
}
#endif

inline clr_v3 shade_block(uint16 tri, float16 sx, float16 sy, float16 d, const clr_ViewParams* view,
                          const clr_ShadeParams* sp, const ShadeInputs* in) {
  __global const clr_ShadeTri* T = in->tris;
  float16 dx = sx - CLR_GATHER16(T, tri, ref_x), dy = sy - CLR_GATHER16(T, tri, ref_y);
  uint16 flags = CLR_GATHER16_U(T, tri, flags);
  uint16 shading = (flags >> CLR_TRI_SHADING_SHIFT) & CLR_TRI_SHADING_MASK;
#ifdef CLR_GEOMETRIC_AOV
  return geometric_aov(tri, sx, sy, dx, dy, d, flags, shading, view, sp, in);
#endif
  int16 linear = screen_linear_lanes(flags);
  int16 back = (flags & CLR_TRI_BACK_FACE) != 0;
  clr_v3 color = v3s(0.0f, 0.0f, 0.0f);
#ifdef CLR_HAS_SHADOWS
  /* Shadows are tested per sample in every shading model, at the true
     surface point; the receiver plane is the triangle's own (geometric) plane,
     the surface the shadow map actually stored. */
  clr_v3 p_true = sample_view_position(sx, sy, d, view);
  clr_v3 n_shadow = v3(CLR_GATHER16(T, tri, face_n[0]), CLR_GATHER16(T, tri, face_n[1]),
                       CLR_GATHER16(T, tri, face_n[2]));
  float16 vis[CLR_SHADOW_SLOTS];
  for (uint k = 0; k < CLR_SHADOW_SLOTS; ++k)
    vis[k] = slot_visibility(k, p_true, n_shadow, in);
#endif
#ifdef CLR_HAS_PHONG
  int16 phong = shading == (uint16)CLR_SHADING_PHONG;
  if (any(phong)) {
    clr_v3 p = surface_position(tri, sx, sy, dx, dy, d, linear, view, in);
    clr_v3 n = shading_normal(T, tri, dx, dy, back);
    clr_v3 v = clr_view_vector(p, view->orthographic);
    clr_Mat16 m = clr_material_gather(in->mats, CLR_GATHER16_U(T, tri, material));
    clr_v3 c = v3_add(clr_ambient_emissive(&m, sp), clr_light_sum(in->lights, sp, -1, p, n, v, &m));
#ifdef CLR_HAS_SHADOWS
    for (uint k = 0; k < CLR_SHADOW_SLOTS; ++k)
      c = v3_mad(clr_light_sum(in->lights, sp, (int)k, p, n, v, &m), vis[k], c);
#endif
    color = v3_select(color, c, phong);
  }
#endif
#if defined(CLR_HAS_GOURAUD) || defined(CLR_HAS_FLAT)
  int16 interp = shading != (uint16)CLR_SHADING_PHONG;
  if (any(interp)) {
    float16 scale = select((float16)1.0f, d, shading == (uint16)CLR_SHADING_GOURAUD && !linear);
    clr_v3 c = color_set(in->shade_colors, tri, 0, dx, dy, scale);
#ifdef CLR_HAS_SHADOWS
    for (uint k = 0; k < CLR_SHADOW_SLOTS; ++k)
      c = v3_mad(color_set(in->shade_colors, tri, (int)k + 1, dx, dy, scale), vis[k], c);
#endif
    color = v3_select(color, c, interp);
  }
#endif
  return color;
}

__kernel void shade_samples(__global const ulong* vis, uint pitch, clr_ViewParams view,
                            clr_ShadeParams sp, __global const clr_ShadowLight* shadow_lights,
                            __global const clr_ShadowView* shadow_views,
                            __global const uint* shadow_maps, __global const clr_ShadeTri* shade_tris,
                            __global const clr_Material* mats, __global const clr_Light* lights,
                            __global const float* shade_colors,
                            __global const float* shade_positions,
                            __global const uint* planar_mask, __global const uint4* tris,
                            __global const uint* object_receivers,
                            __global const int* volume_stencil, __global float* color,
                            uint plane_stride) {
  uint x0 = get_global_id(0) * 16, y = get_global_id(1);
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
    ShadeInputs in;
#ifdef CLR_HAS_SHADOWS
    in.shadow_lights = shadow_lights;
    in.shadow_views = shadow_views;
    in.shadow_maps = shadow_maps;
#endif
#ifdef CLR_HAS_SHADOW_VOLUME
    in.volume_stencil = volume_stencil;
    in.sample_offset = offset;
    in.stencil_stride = plane_stride;
#endif
#ifdef CLR_HAS_PLANAR_SHADOW
    in.planar_bits = vload16(0, planar_mask + offset);
    in.receiver_bits = CLR_GATHER16_ARRAY_U(object_receivers, CLR_GATHER16_U(tris, tri, w));
#endif
    in.tris = shade_tris;
    in.mats = mats;
    in.lights = lights;
    in.shade_colors = shade_colors;
    in.shade_positions = shade_positions;
    clr_v3 lit = shade_block(tri, sx, sy, d, &view, &sp, &in);
    c = v3_select(lit, c, background);
  }
  vstore16(c.x, 0, color + offset);
  vstore16(c.y, 0, color + plane_stride + offset);
  vstore16(c.z, 0, color + 2 * plane_stride + offset);
}
