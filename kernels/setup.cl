/* setup.cl - triangle setup, 16 triangles per work-item.
 * Consumes tris (v0, v1, v2, object), vtx from vertex.cl and the objects'
 * cull flags; culls back faces and triangles outside the view, clips at the
 * near plane and the guard band (clip.clh, the rare scalar path), snaps to
 * subpixels and emits clr_RasterTri records (setup_tris, allocated with one
 * atomic per work-item, overflow counted). Nothing for shading: shading
 * recomputes what it needs per sample from the triangle id (shade.cl), so
 * the many triangles that end up hidden cost no attribute setup.
 */
#include "clip.clh"
#include "clr_shared.h"
#include "lib/fixed_point.clh"
#include "lib/precise.clh"
#include "lib/vec16.clh"

CLR_INLINE float4 load_clip_vertex(__global const float* vtx, uint stride, uint v) {
  return (float4)(vtx[CLR_VTX_AT(CLR_VTX_X, v, stride)], vtx[CLR_VTX_AT(CLR_VTX_Y, v, stride)],
                  vtx[CLR_VTX_AT(CLR_VTX_W, v, stride)], vtx[CLR_VTX_AT(CLR_VTX_D, v, stride)]);
}

/* True when all three vertices are outside one of the view's planes. */
CLR_INLINE bool outside_view(float4 v0, float4 v1, float4 v2, const clr_ViewParams* view) {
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
CLR_INLINE real homogeneous_det(float4 v0, float4 v1, float4 v2) {
  real3 c0 = (real3)(v0.x, v0.y, v0.z), c1 = (real3)(v1.x, v1.y, v1.z), c2 = (real3)(v2.x, v2.y, v2.z);
  return dot(c0, cross(c1, c2));
}

/* Projects and snaps one clipped vertex; z is the depth value interpolated by the rasterizer. */
CLR_INLINE int2 snap_vertex(float4 v) {
  return convert_int2_rte((float2)(v.x, v.y) / v.z * (float)CLR_SUBPIXEL_SIZE);
}
CLR_INLINE float vertex_depth(float4 v, uint orthographic) {
  return orthographic ? v.w : 1.0f / v.w;
}

CLR_INLINE void set_edge(__global clr_RasterTri* t, int i, int2 from, int2 to) {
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
CLR_INLINE void emit_raster_tri(float4 p0, float4 p1, float4 p2, uint tri_id, int front_sign, float sort_depth,
                                const clr_ViewParams* view, __global clr_RasterTri* setup_tris,
                                volatile __global clr_Counters* counters) {
  int2 s0 = snap_vertex(p0), s1 = snap_vertex(p1), s2 = snap_vertex(p2);
  long area2 = (long)(s1.x - s0.x) * (s2.y - s0.y) - (long)(s2.x - s0.x) * (s1.y - s0.y);
  if (area2 == 0 || (area2 > 0) != (front_sign > 0))
    return; /* degenerate after snapping */
  float z0 = vertex_depth(p0, view->orthographic), z1 = vertex_depth(p1, view->orthographic),
        z2 = vertex_depth(p2, view->orthographic);
  if (area2 < 0) { /* orient so that the interior has E_i > 0 */
    int2 ts = s1;
    s1 = s2;
    s2 = ts;
    float tz = z1;
    z1 = z2;
    z2 = tz;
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

CLR_INLINE void setup_triangle_impl(uint tri_id, __global const uint4* tris, __global const clr_ObjectXform* xforms,
                                    __global const float* vtx, uint stride, const clr_ViewParams* view,
                                    __global clr_RasterTri* setup_tris, volatile __global clr_Counters* counters) {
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
  int front_sign = back_face ? 1 : -1;                     /* sign of the snapped area for this facing */
  float sort_depth = (v0.w + v1.w + v2.w) * (1.0f / 3.0f); /* centroid view depth */
  if (inside) {
    emit_raster_tri(v0, v1, v2, tri_id, front_sign, sort_depth, view, setup_tris, counters);
  } else {
    atomic_inc(&counters->clipped);
    float4 poly[CLR_MAX_CLIP_VERTS];
    int n = clip_triangle(v0, v1, v2, view->near, w, h, poly);
    for (int i = 1; i + 1 < n; ++i)
      emit_raster_tri(poly[0], poly[i], poly[i + 1], tri_id, front_sign, sort_depth, view, setup_tris, counters);
  }
}

/* ---- 16 triangles per work-item ------------------------------------------
 * The common case (triangle fully inside the guard band and in front of the
 * near plane) is culled, snapped, set up and written in float16/double16
 * lanes; lanes that need clipping fall back to setup_triangle_impl. */

#define LANE16 ((uint16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15))

CLR_INLINE float16 gather_component(__global const float* vtx, uint stride, int comp, uint16 v) {
  __global const float* a = vtx + CLR_VTX_AT(comp, 0, stride);
  uint16 idx = v * 4u;
  return CLR_GATHER16_ARRAY(a, idx);
}

typedef struct Verts16 {
  float16 X[3], Y[3], W[3], D[3];
} Verts16;

CLR_INLINE int16 inside_guard(const Verts16* v, int k, const clr_ViewParams* view) {
  float w = (float)view->width, h = (float)view->height;
  return v->D[k] >= view->near && v->X[k] + CLR_GUARD_PIXELS * v->W[k] >= 0.0f &&
         (w + CLR_GUARD_PIXELS) * v->W[k] - v->X[k] >= 0.0f && v->Y[k] + CLR_GUARD_PIXELS * v->W[k] >= 0.0f &&
         (h + CLR_GUARD_PIXELS) * v->W[k] - v->Y[k] >= 0.0f;
}

CLR_INLINE int16 outside_view16(const Verts16* v, const clr_ViewParams* view) {
  float w = (float)view->width, h = (float)view->height;
  int16 o = v->D[0] < view->near && v->D[1] < view->near && v->D[2] < view->near;
  o |= v->D[0] > view->far && v->D[1] > view->far && v->D[2] > view->far;
  o |= v->X[0] < 0.0f && v->X[1] < 0.0f && v->X[2] < 0.0f;
  o |= v->X[0] > w * v->W[0] && v->X[1] > w * v->W[1] && v->X[2] > w * v->W[2];
  o |= v->Y[0] < 0.0f && v->Y[1] < 0.0f && v->Y[2] < 0.0f;
  o |= v->Y[0] > h * v->W[0] && v->Y[1] > h * v->W[1] && v->Y[2] > h * v->W[2];
  return o;
}

CLR_INLINE uint popcount16(int16 m) {
  return (uint)clr_hsum16(m & 1);
}

/* Edge i from vertex `from` to `to`: a = -dy, b = dx, c = dy*from.x - dx*from.y. */
CLR_INLINE void edge16(int16 fx, int16 fy, int16 tx, int16 ty, int16* a, int16* b, long16* c, int16* not_top_left) {
  int16 dx = tx - fx, dy = ty - fy;
  *a = -dy;
  *b = dx;
  *c = convert_long16(dy) * convert_long16(fx) - convert_long16(dx) * convert_long16(fy);
  *not_top_left = !(*a > 0 || (*a == 0 && *b > 0));
}

/* The work-group's counts, added to the counters by its first work-item: one
 * locked add per kind and work-group instead of per work-item (a locked add
 * waits for every store before it to drain: the previous records). */
typedef struct GroupCounts {
  uint outside[CLR_COUNT_GROUP_MAX], culled[CLR_COUNT_GROUP_MAX], emit[CLR_COUNT_GROUP_MAX];
  uint base; /* the group's first setup_tris slot */
} GroupCounts;

/* Slot of this work-item's first record, after the group's one allocation. */
CLR_INLINE uint group_slots(__local GroupCounts* g, uint n_out, uint n_cull, uint n_emit,
                            volatile __global clr_Counters* counters) {
  uint lid = get_local_id(0);
  g->outside[lid] = n_out;
  g->culled[lid] = n_cull;
  g->emit[lid] = n_emit;
  barrier(CLK_LOCAL_MEM_FENCE);
  if (lid == 0) {
    uint o = 0, c = 0, e = 0;
    for (uint i = 0; i < get_local_size(0); ++i) {
      o += g->outside[i];
      c += g->culled[i];
      e += g->emit[i];
    }
    if (o)
      atomic_add(&counters->outside, o);
    if (c)
      atomic_add(&counters->culled, c);
    g->base = e ? atomic_add(&counters->raster_tris, e) : 0u;
  }
  barrier(CLK_LOCAL_MEM_FENCE);
  uint slot = g->base;
  for (uint i = 0; i < lid; ++i)
    slot += g->emit[i];
  return slot;
}

__kernel void setup_triangles(CLR_PARAMS(setup_triangles)) {
  __local GroupCounts group;
  uint first = get_global_id(0) * 16;
  /* Items past the last triangle (the grid is whole work-groups) take part
     in the group's counting with no lanes. */
  uint16 tid = first + LANE16;
  int16 valid = tid < (uint16)view.tri_count;
  uint16 tc = min(tid, (uint16)(max(view.tri_count, 1u) - 1));
  uint16 i0 = CLR_GATHER16_U(tris, tc, x), i1 = CLR_GATHER16_U(tris, tc, y), i2 = CLR_GATHER16_U(tris, tc, z);
  uint16 obj = CLR_GATHER16_U(tris, tc, w);
  int16 skip = CLR_GATHER16_U(xforms, obj, skip) != 0u;
  int16 cull_back = CLR_GATHER16_U(xforms, obj, cull_back) != 0u;
  uint16 vi[3] = {i0, i1, i2};
  Verts16 v;
  for (int k = 0; k < 3; ++k) {
    v.X[k] = gather_component(vtx, stride, CLR_VTX_X, vi[k]);
    v.Y[k] = gather_component(vtx, stride, CLR_VTX_Y, vi[k]);
    v.W[k] = gather_component(vtx, stride, CLR_VTX_W, vi[k]);
    v.D[k] = gather_component(vtx, stride, CLR_VTX_D, vi[k]);
  }
  int16 active = valid & !skip;
  int16 outside = active & outside_view16(&v, &view);
  active &= !outside;
  int16 inside = inside_guard(&v, 0, &view) & inside_guard(&v, 1, &view) & inside_guard(&v, 2, &view);
  int16 to_clip = active & !inside;
  int16 fast = active & inside;
  /* Snap (as snap_vertex) and the exact doubled area. */
  int16 sx[3], sy[3];
  for (int k = 0; k < 3; ++k) {
    sx[k] = convert_int16_rte(v.X[k] / v.W[k] * (float)CLR_SUBPIXEL_SIZE);
    sy[k] = convert_int16_rte(v.Y[k] / v.W[k] * (float)CLR_SUBPIXEL_SIZE);
  }
  long16 area2 = convert_long16(sx[1] - sx[0]) * convert_long16(sy[2] - sy[0]) -
                 convert_long16(sx[2] - sx[0]) * convert_long16(sy[1] - sy[0]);
  int16 back = convert_int16(area2 > 0);
  int16 culled = fast & (convert_int16(area2 == 0) | (back & cull_back));
  int16 drawn = fast & !culled;
  /* Orient: interior has E_i > 0 (swap v1, v2 where the area is negative). */
  int16 neg = convert_int16(area2 < 0);
  int16 ox1 = select(sx[1], sx[2], neg), oy1 = select(sy[1], sy[2], neg);
  int16 ox2 = select(sx[2], sx[1], neg), oy2 = select(sy[2], sy[1], neg);
  long16 area = select(area2, -area2, convert_long16(neg));
  float16 z[3];
  for (int k = 0; k < 3; ++k)
    z[k] = view.orthographic ? v.D[k] : 1.0f / v.W[k];
  float16 oz1 = select(z[1], z[2], neg), oz2 = select(z[2], z[1], neg);
  int16 min_x = (min(min(sx[0], sx[1]), sx[2]) - CLR_SAMPLE_CENTER + CLR_SUBPIXEL_SIZE - 1) >> CLR_SUBPIXEL_LOG2;
  int16 min_y = (min(min(sy[0], sy[1]), sy[2]) - CLR_SAMPLE_CENTER + CLR_SUBPIXEL_SIZE - 1) >> CLR_SUBPIXEL_LOG2;
  int16 max_x = (max(max(sx[0], sx[1]), sx[2]) - CLR_SAMPLE_CENTER) >> CLR_SUBPIXEL_LOG2;
  int16 max_y = (max(max(sy[0], sy[1]), sy[2]) - CLR_SAMPLE_CENTER) >> CLR_SUBPIXEL_LOG2;
  min_x = max(min_x, 0);
  min_y = max(min_y, 0);
  max_x = min(max_x, (int)view.width - 1);
  max_y = min(max_y, (int)view.height - 1);
  int16 emit = drawn & (min_x <= max_x) & (min_y <= max_y);
  int16 ea[3], eb[3], ntl[3];
  long16 ec[3];
  edge16(ox1, oy1, ox2, oy2, &ea[0], &eb[0], &ec[0], &ntl[0]);
  edge16(ox2, oy2, sx[0], sy[0], &ea[1], &eb[1], &ec[1], &ntl[1]);
  edge16(sx[0], sy[0], ox1, oy1, &ea[2], &eb[2], &ec[2], &ntl[2]);
  /* Small: |E| <= 2 * 256^2 * S * (S + 16) < 2^31 over the triangle's bounding
     box widened by a tile, for S = CLR_SMALL_TRI_SAMPLES. */
  int16 extent = max(max(max(sx[0], sx[1]), sx[2]) - min(min(sx[0], sx[1]), sx[2]),
                     max(max(sy[0], sy[1]), sy[2]) - min(min(sy[0], sy[1]), sy[2]));
  int16 small = extent <= (int16)(CLR_SMALL_TRI_SAMPLES * CLR_SUBPIXEL_SIZE);
  uint16 bias = (as_uint16(ntl[0]) & 1u) | ((as_uint16(ntl[1]) & 1u) << 1) | ((as_uint16(ntl[2]) & 1u) << 2) |
                (as_uint16(back) & CLR_RASTER_BACK) | (as_uint16(small) & CLR_RASTER_SMALL);
  float16 inv_area = 1.0f / convert_float16(area);
  float16 sort_depth = (v.D[0] + v.D[1] + v.D[2]) * (1.0f / 3.0f);
  uint n_out = popcount16(outside), n_cull = popcount16(culled), n_emit = popcount16(emit);
  uint slot = group_slots(&group, n_out, n_cull, n_emit, counters);
  if (n_emit) {
    int m[16];
    vstore16(emit, 0, m);
    uint w[24][16];
#define LANES_TO(ROW, VEC) vstore16(as_uint16(VEC), 0, w[ROW])
    LANES_TO(0, ea[0]);
    LANES_TO(1, ea[1]);
    LANES_TO(2, ea[2]);
    LANES_TO(3, eb[0]);
    LANES_TO(4, eb[1]);
    LANES_TO(5, eb[2]);
    for (int e = 0; e < 3; ++e) {
      LANES_TO(6 + e, convert_uint16(as_ulong16(ec[e]) & 0xffffffffUL));
      LANES_TO(9 + e, convert_uint16(as_ulong16(ec[e]) >> 32));
    }
    LANES_TO(12, z[0]);
    LANES_TO(13, oz1);
    LANES_TO(14, oz2);
    LANES_TO(15, inv_area);
    LANES_TO(16, min_x);
    LANES_TO(17, min_y);
    LANES_TO(18, max_x);
    LANES_TO(19, max_y);
    LANES_TO(20, tid);
    LANES_TO(21, bias);
    LANES_TO(22, sort_depth);
#undef LANES_TO
    for (int k = 0; k < 16; ++k) {
      if (!m[k])
        continue;
      uint dst = slot++;
      if (dst >= view.raster_capacity)
        continue; /* counted: the host grows setup_tris and renders again */
      __global uint* r = (__global uint*)(setup_tris + dst);
      for (int f = 0; f < 23; ++f)
        r[f] = w[f][k];
      r[23] = 0u;
    }
  }
  if (clr_any(to_clip)) {
    int c[16];
    vstore16(to_clip, 0, c);
    for (int k = 0; k < 16; ++k)
      if (c[k])
        setup_triangle_impl(first + k, tris, xforms, vtx, stride, &view, setup_tris, counters);
  }
}
