/* setup.cl - triangle setup: one input triangle per work-item.
 * Consumes tris (v0, v1, v2, object), vtx from vertex.cl and the objects'
 * cull/shading flags; culls back faces and triangles outside the view, clips
 * at the near plane and the guard band (clip.clh), snaps to subpixels and
 * emits clr_RasterTri records (setup_tris, allocated with an atomic counter,
 * overflow counted) plus, for shaded views, the clr_ShadeTri of the triangle.
 */
#include "clr_shared.h"
#include "clip.clh"
#include "lib/fixed_point.clh"
#include "lib/precise.clh"

inline float4 load_clip_vertex(__global const float* vtx, uint stride, uint v) {
  return (float4)(vtx[CLR_VTX_X * stride + v], vtx[CLR_VTX_Y * stride + v],
                  vtx[CLR_VTX_W * stride + v], vtx[CLR_VTX_D * stride + v]);
}

/* True when all three vertices are outside one of the view's planes. */
inline bool outside_view(float4 v0, float4 v1, float4 v2, const clr_ViewParams* view) {
  float w = (float)view->width, h = (float)view->height;
  if (v0.w < view->near && v1.w < view->near && v2.w < view->near)
    return true;
  if (v0.w > view->far && v1.w > view->far && v2.w > view->far)
    return true;
  if (v0.x < 0.0f && v1.x < 0.0f && v2.x < 0.0f)
    return true;
  if (v0.x > w * v0.z && v1.x > w * v1.z && v2.x > w * v2.z)
    return true;
  if (v0.y < 0.0f && v1.y < 0.0f && v2.y < 0.0f)
    return true;
  return v0.y > h * v0.z && v1.y > h * v1.z && v2.y > h * v2.z;
}

/* det [X; Y; W] of the three vertices: < 0 for a front face (counter-clockwise
 * in y-up NDC is clockwise in y-down sample space), valid for any w. */
inline real homogeneous_det(float4 v0, float4 v1, float4 v2) {
  real3 c0 = (real3)(v0.x, v0.y, v0.z), c1 = (real3)(v1.x, v1.y, v1.z), c2 = (real3)(v2.x, v2.y, v2.z);
  return dot(c0, cross(c1, c2));
}

/* Projects and snaps one clipped vertex; z is the depth value interpolated by the rasterizer. */
inline int2 snap_vertex(float4 v) { return convert_int2_rte((float2)(v.x, v.y) / v.z * (float)CLR_SUBPIXEL_SIZE); }
inline float vertex_depth(float4 v, uint orthographic) { return orthographic ? v.w : 1.0f / v.w; }

inline void set_edge(__global clr_RasterTri* t, int i, int2 from, int2 to) {
  int2 d = to - from;
  t->a[i] = -d.y;
  t->b[i] = d.x;
  long c = (long)d.y * from.x - (long)d.x * from.y;
  t->c_lo[i] = (uint)((ulong)c & 0xffffffffUL);
  t->c_hi[i] = (int)(c >> 32);
  if (edge_bias(-d.y, d.x))
    t->bias |= 1u << i;
}

/* Writes one raster triangle if it covers any sample; `front_sign` is the
 * expected sign of the snapped area (a piece whose snapped area has the other
 * sign or is zero is a sliver that vanished in snapping). */
inline void emit_raster_tri(float4 p0, float4 p1, float4 p2, uint tri_id, int front_sign,
                            float sort_depth, const clr_ViewParams* view,
                            __global clr_RasterTri* setup_tris, volatile __global clr_Counters* counters) {
  int2 s0 = snap_vertex(p0), s1 = snap_vertex(p1), s2 = snap_vertex(p2);
  long area2 = (long)(s1.x - s0.x) * (s2.y - s0.y) - (long)(s2.x - s0.x) * (s1.y - s0.y);
  if (area2 == 0 || (area2 > 0) != (front_sign > 0))
    return; /* degenerate after snapping */
  float z0 = vertex_depth(p0, view->orthographic), z1 = vertex_depth(p1, view->orthographic),
        z2 = vertex_depth(p2, view->orthographic);
  if (area2 < 0) { /* orient so that the interior has E_i > 0 */
    int2 ts = s1; s1 = s2; s2 = ts;
    float tz = z1; z1 = z2; z2 = tz;
    area2 = -area2;
  }
  int min_x = (min(min(s0.x, s1.x), s2.x) - CLR_SAMPLE_CENTER + CLR_SUBPIXEL_SIZE - 1) >> CLR_SUBPIXEL_LOG2;
  int min_y = (min(min(s0.y, s1.y), s2.y) - CLR_SAMPLE_CENTER + CLR_SUBPIXEL_SIZE - 1) >> CLR_SUBPIXEL_LOG2;
  int max_x = (max(max(s0.x, s1.x), s2.x) - CLR_SAMPLE_CENTER) >> CLR_SUBPIXEL_LOG2;
  int max_y = (max(max(s0.y, s1.y), s2.y) - CLR_SAMPLE_CENTER) >> CLR_SUBPIXEL_LOG2;
  min_x = max(min_x, 0);
  min_y = max(min_y, 0);
  max_x = min(max_x, (int)view->width - 1);
  max_y = min(max_y, (int)view->height - 1);
  if (min_x > max_x || min_y > max_y)
    return; /* covers no sample centre */
  uint slot = atomic_inc(&counters->raster_tris);
  if (slot >= view->raster_capacity)
    return; /* counted: the host grows setup_tris and renders again */
  __global clr_RasterTri* t = setup_tris + slot;
  t->bias = 0;
  set_edge(t, 0, s1, s2);
  set_edge(t, 1, s2, s0);
  set_edge(t, 2, s0, s1);
  if (front_sign > 0)
    t->bias |= CLR_RASTER_BACK;
  t->z[0] = z0;
  t->z[1] = z1;
  t->z[2] = z2;
  t->inv_area = 1.0f / (float)area2;
  t->min_x = min_x;
  t->min_y = min_y;
  t->max_x = max_x;
  t->max_y = max_y;
  t->tri_id = tri_id;
  t->sort_key = as_uint(fmax(sort_depth, 0.0f));
}

#ifndef CLR_DEPTH_ONLY
/* Attribute planes of the original triangle: with columns c_i = (X'_i, Y'_i, W_i)
 * (X' = X - ref_x*W), lambda_i / w = (c_{i+1} x c_{i+2}) . (x', y', 1) / det.
 * Valid for vertices behind the eye too, so clipped pieces share them. */
typedef struct PlaneBasis {
  real3 r[3];
} PlaneBasis;

inline PlaneBasis plane_basis(float4 v0, float4 v1, float4 v2, float2 ref, real det) {
  real3 c0 = (real3)(v0.x - ref.x * v0.z, v0.y - ref.y * v0.z, v0.z);
  real3 c1 = (real3)(v1.x - ref.x * v1.z, v1.y - ref.y * v1.z, v1.z);
  real3 c2 = (real3)(v2.x - ref.x * v2.z, v2.y - ref.y * v2.z, v2.z);
  real inv_det = 1.0 / det;
  PlaneBasis b;
  b.r[0] = cross(c1, c2) * inv_det;
  b.r[1] = cross(c2, c0) * inv_det;
  b.r[2] = cross(c0, c1) * inv_det;
  return b;
}

/* Screen-linear planes (perspective_correct: false): the same construction on
 * the projected vertices (w = 1), giving plain 2D barycentrics. */
inline PlaneBasis screen_linear_basis(float4 v0, float4 v1, float4 v2, float2 ref) {
  float4 p0 = (float4)(v0.x / v0.z, v0.y / v0.z, 1.0f, 0.0f);
  float4 p1 = (float4)(v1.x / v1.z, v1.y / v1.z, 1.0f, 0.0f);
  float4 p2 = (float4)(v2.x / v2.z, v2.y / v2.z, 1.0f, 0.0f);
  real3 c0 = (real3)(p0.x - ref.x, p0.y - ref.y, 1), c1 = (real3)(p1.x - ref.x, p1.y - ref.y, 1),
        c2 = (real3)(p2.x - ref.x, p2.y - ref.y, 1);
  return plane_basis(p0, p1, p2, ref, dot(c0, cross(c1, c2)));
}

/* The plane of attribute/w for per-vertex values a0, a1, a2, stored as 3 floats. */
inline void store_plane(const PlaneBasis* b, real a0, real a1, real a2, __global float* dst) {
  real3 plane = b->r[0] * a0 + b->r[1] * a1 + b->r[2] * a2;
  dst[0] = (float)plane.x;
  dst[1] = (float)plane.y;
  dst[2] = (float)plane.z;
}

inline real3 load_view_pos(__global const float* vtx, uint stride, uint v) {
  return (real3)(vtx[CLR_VTX_PX * stride + v], vtx[CLR_VTX_PY * stride + v], vtx[CLR_VTX_PZ * stride + v]);
}

inline void write_shade_tri(const PlaneBasis* b, float2 ref, uint3 vi, uint flags, uint tri_id,
                            uint material, uint shading, __global const float* vtx, uint stride,
                            __global const float4* tri_normal, __global const clr_ObjectXform* obj,
                            __global clr_ShadeTri* shade_tris) {
  __global clr_ShadeTri* s = shade_tris + tri_id;
  for (int k = 0; k < 3; ++k) {
    __global const float* n = vtx + (CLR_VTX_NX + k) * stride;
    store_plane(b, n[vi.x], n[vi.y], n[vi.z], s->n_plane + 3 * k);
  }
  /* The object-space face normal through the normal matrix: exact for
     axis-aligned faces, no cancellation for small triangles far away. */
  float4 on = tri_normal[tri_id];
  __global const float* nm = obj->normal;
  real3 fn = (real3)(nm[0] * on.x + nm[1] * on.y + nm[2] * on.z, nm[4] * on.x + nm[5] * on.y + nm[6] * on.z,
                     nm[8] * on.x + nm[9] * on.y + nm[10] * on.z);
  real len = length(fn);
  fn = len > 0 ? fn / len : (real3)(0, 0, 1);
  s->face_n[0] = (float)fn.x;
  s->face_n[1] = (float)fn.y;
  s->face_n[2] = (float)fn.z;
  s->ref_x = ref.x;
  s->ref_y = ref.y;
  s->material = material;
  s->flags = flags | (shading << CLR_TRI_SHADING_SHIFT);
}

#ifdef CLR_SCREEN_LINEAR
/* Screen-linear view-position planes (the positions themselves, not over w). */
inline void write_shade_positions(const PlaneBasis* b, uint3 vi, uint tri_id, __global const float* vtx,
                                  uint stride, __global float* shade_positions) {
  for (int k = 0; k < 3; ++k) {
    __global const float* p = vtx + (CLR_VTX_PX + k) * stride;
    store_plane(b, p[vi.x], p[vi.y], p[vi.z], shade_positions + (size_t)tri_id * 9 + 3 * k);
  }
}
#endif

#if defined(CLR_HAS_GOURAUD) || defined(CLR_HAS_FLAT)
/* Colour-set planes of a Gouraud triangle (colour/w planes of its vertex
 * colours) or a flat one (constant planes: 0, 0, colour). */
inline void write_shade_colors(const PlaneBasis* b, uint3 vi, uint back_face, uint tri_id,
                               uint shading, __global const float* vtx_colors, uint stride,
                               __global const float* tri_colors, uint tri_stride,
                               __global float* shade_colors) {
  __global float* dst = shade_colors + (size_t)tri_id * CLR_COLOR_RECORD_FLOATS;
  __global float* w_plane = dst + CLR_COLOR_SETS * CLR_COLOR_SET_FLOATS;
  if (shading == CLR_SHADING_GOURAUD) {
    store_plane(b, 1.0, 1.0, 1.0, w_plane); /* sum of lambda_i / w = 1 / w */
  } else {
    w_plane[0] = 0.0f;
    w_plane[1] = 0.0f;
    w_plane[2] = 1.0f;
  }
  for (int s = 0; s < CLR_COLOR_SETS; ++s) {
    for (int c = 0; c < 3; ++c) {
      __global float* plane = dst + s * CLR_COLOR_SET_FLOATS + 3 * c;
      uint comp = (back_face * CLR_COLOR_SETS + s) * 3 + c;
      if (shading == CLR_SHADING_GOURAUD) {
        __global const float* col = vtx_colors + comp * stride;
        store_plane(b, col[vi.x], col[vi.y], col[vi.z], plane);
      } else {
        plane[0] = 0.0f;
        plane[1] = 0.0f;
        plane[2] = tri_colors[comp * tri_stride + tri_id];
      }
    }
  }
}
#endif
#endif

/* Where Gouraud/flat colour sets come from and go to (unused otherwise). */
typedef struct SetupColors {
  __global const float* vtx_colors; /* vertex_light output, vertex stride */
  __global const float* tri_colors; /* face_light output, tri_stride */
  uint tri_stride;
  __global float* shade_colors;     /* per visible triangle colour-set planes */
  __global float* shade_positions;  /* screen-linear mode: position planes */
  __global const float4* tri_normal; /* object-space face normals */
} SetupColors;

inline void setup_triangle_impl(uint tri_id, __global const uint4* tris,
                                __global const uint* tri_material,
                                __global const clr_ObjectXform* xforms, __global const float* vtx,
                                uint stride, const clr_ViewParams* view,
                                __global clr_RasterTri* setup_tris, __global clr_ShadeTri* shade_tris,
                                const SetupColors* attr, volatile __global clr_Counters* counters) {
  uint4 t = tris[tri_id];
  __global const clr_ObjectXform* obj = xforms + t.w;
  if (obj->skip)
    return; /* not drawn in this view (a non-caster in a shadow view) */
  float4 v0 = load_clip_vertex(vtx, stride, t.x), v1 = load_clip_vertex(vtx, stride, t.y),
         v2 = load_clip_vertex(vtx, stride, t.z);
  if (outside_view(v0, v1, v2, view)) {
    atomic_inc(&counters->outside);
    return;
  }
  float w = (float)view->width, h = (float)view->height;
  bool inside = clip_inside_all(v0, view->near, w, h) && clip_inside_all(v1, view->near, w, h) &&
                clip_inside_all(v2, view->near, w, h);
  real det = homogeneous_det(v0, v1, v2);
  if (inside) {
    /* Unclipped: the snapped area decides facing and degeneracy (as on GPUs),
       so facing agrees with the coverage the rasterizer computes. */
    int2 s0 = snap_vertex(v0), s1 = snap_vertex(v1), s2 = snap_vertex(v2);
    long area2 = (long)(s1.x - s0.x) * (s2.y - s0.y) - (long)(s2.x - s0.x) * (s1.y - s0.y);
    det = area2 == 0 ? 0 : (area2 > 0 ? fabs(det) : -fabs(det));
  }
  uint back_face = det > 0 ? 1u : 0u;
  if (det == 0 || (back_face && obj->cull_back)) {
    atomic_inc(&counters->culled);
    return;
  }
  int front_sign = back_face ? 1 : -1; /* sign of the snapped area for this facing */
  float sort_depth = (v0.w + v1.w + v2.w) * (1.0f / 3.0f); /* centroid view depth */
  float2 ref;
  if (inside) {
    ref = ((float2)(v0.x, v0.y) / v0.z + (float2)(v1.x, v1.y) / v1.z + (float2)(v2.x, v2.y) / v2.z) / 3.0f;
    emit_raster_tri(v0, v1, v2, tri_id, front_sign, sort_depth, view, setup_tris, counters);
  } else {
    atomic_inc(&counters->clipped);
    float4 poly[CLR_MAX_CLIP_VERTS];
    int n = clip_triangle(v0, v1, v2, view->near, w, h, poly);
    if (n == 0)
      return;
    ref = (float2)(0.0f, 0.0f);
    for (int i = 0; i < n; ++i)
      ref += (float2)(poly[i].x, poly[i].y) / poly[i].z;
    ref /= (float)n;
    for (int i = 1; i + 1 < n; ++i)
      emit_raster_tri(poly[0], poly[i], poly[i + 1], tri_id, front_sign, sort_depth, view, setup_tris,
                      counters);
  }
#ifndef CLR_DEPTH_ONLY
  uint flags = back_face;
#ifdef CLR_SCREEN_LINEAR
  /* Clipped triangles have vertices behind the eye, whose projection means
     nothing: they keep perspective-correct planes (flagged). */
  PlaneBasis basis = inside ? screen_linear_basis(v0, v1, v2, ref) : plane_basis(v0, v1, v2, ref, det);
  flags |= inside ? 0u : CLR_TRI_PERSPECTIVE;
  write_shade_positions(&basis, t.xyz, tri_id, vtx, stride, attr->shade_positions);
#else
  PlaneBasis basis = plane_basis(v0, v1, v2, ref, det);
#endif
  write_shade_tri(&basis, ref, t.xyz, flags, tri_id, tri_material[tri_id], obj->shading, vtx,
                  stride, attr->tri_normal, obj, shade_tris);
#if defined(CLR_HAS_GOURAUD) || defined(CLR_HAS_FLAT)
  if (obj->shading != CLR_SHADING_PHONG)
    write_shade_colors(&basis, t.xyz, back_face, tri_id, obj->shading, attr->vtx_colors, stride,
                       attr->tri_colors, attr->tri_stride, attr->shade_colors);
#endif
#endif
}

__kernel void setup_triangles(__global const uint4* tris, __global const uint* tri_material,
                              __global const clr_ObjectXform* xforms, __global const float* vtx,
                              uint stride, clr_ViewParams view, __global clr_RasterTri* setup_tris,
                              __global clr_ShadeTri* shade_tris, __global const float* vtx_colors,
                              __global const float* tri_colors, uint tri_stride,
                              __global float* shade_colors, __global float* shade_positions,
                              __global const float4* tri_normal, volatile __global clr_Counters* counters) {
  uint tri_id = get_global_id(0);
  SetupColors attr = {vtx_colors, tri_colors, tri_stride, shade_colors, shade_positions, tri_normal};
  if (tri_id < view.tri_count)
    setup_triangle_impl(tri_id, tris, tri_material, xforms, vtx, stride, &view, setup_tris,
                        shade_tris, &attr, counters);
}
