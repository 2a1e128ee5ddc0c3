/* setup.cl - triangle setup, CLR_LANES triangles per work-item.
 * Consumes tris (v0, v1, v2, object), vtx from vertex.cl and the objects'
 * cull flags; culls back faces and triangles outside the view, snaps to
 * subpixels and emits clr_RasterTri records (setup_tris; a work-group takes
 * its slots with one atomic, overflow counted). Triangles that cross the near
 * plane or the guard band are clipped (clip.clh) one at a time, their pieces
 * gathered into lanes again: every record is built by the same lane code
 * (raster_tris_lanes). Nothing for shading: shading recomputes what it needs per
 * sample from the triangle id (shade.cl), so the many triangles that end up
 * hidden cost no attribute setup.
 */
#include "clip.clh"
#include "clr_shared.h"
#include "lib/fixed_point.clh"
#include "lib/precise.clh"
#include "lib/vec16.clh"

/* Clip-space vertices (X, Y, W, D) of CLR_LANES triangles, vertex k of lane j
 * in lane j of X[k] ... D[k]. */
typedef struct VertsL {
  floatL X[3], Y[3], W[3], D[3];
} VertsL;

/* Vertices snapped to subpixels (as GPUs do) and the exact doubled area:
 * negative for a front face (counter-clockwise in y-up NDC is clockwise in
 * y-down sample space). */
typedef struct SnappedL {
  intL sx[3], sy[3];
  longL area2;
} SnappedL;

/* (Results by pointer, not by value: a returned struct of vectors is copied.) */
CLR_INLINE void snap_lanes(const VertsL* v, SnappedL* s) {
  for (int k = 0; k < 3; ++k) {
    s->sx[k] = convert_intL_rte(v->X[k] / v->W[k] * (float)CLR_SUBPIXEL_SIZE);
    s->sy[k] = convert_intL_rte(v->Y[k] / v->W[k] * (float)CLR_SUBPIXEL_SIZE);
  }
  s->area2 = convert_longL(s->sx[1] - s->sx[0]) * convert_longL(s->sy[2] - s->sy[0]) -
             convert_longL(s->sx[2] - s->sx[0]) * convert_longL(s->sy[1] - s->sy[0]);
}

/* clr_RasterTri records of CLR_LANES triangles, field by field in lanes. */
typedef struct RasterTriL {
  intL a[3], b[3];
  longL c[3];
  floatL z[3], inv_area;
  intL min_x, min_y, max_x, max_y;
  uintL tri_id, bias;
  floatL sort_depth;
  intL emit; /* lanes that cover a sample centre */
} RasterTriL;

/* Edge i from vertex `from` to `to`: a = -dy, b = dx, c = dy*from.x - dx*from.y;
 * returns -1 where it is not top-left (the rule: lib/fixed_point.clh). */
CLR_INLINE intL edge_lanes(intL fx, intL fy, intL tx, intL ty, intL* a, intL* b, longL* c) {
  intL dx = tx - fx, dy = ty - fy;
  *a = -dy;
  *b = dx;
  *c = convert_longL(dy) * convert_longL(fx) - convert_longL(dx) * convert_longL(fy);
  return !(*a > 0 || (*a == 0 && *b > 0));
}

/* The records of the `drawn` lanes: oriented so that the interior has
 * E_i > 0, with the top-left biases, the sample bounding box clamped to the
 * target, CLR_RASTER_BACK where the snapped area is positive (seen from
 * behind) and CLR_RASTER_SMALL where `small_ok` and the triangle is at most
 * CLR_SMALL_TRI_SAMPLES across. */
CLR_INLINE void raster_tris_lanes(const VertsL* v, const SnappedL* s, intL drawn, intL small_ok, uintL tri_id,
                                  floatL sort_depth, const clr_ViewParams* view, RasterTriL* r) {
  const intL *sx = s->sx, *sy = s->sy;
  /* Orient: swap vertices 1 and 2 where the area is negative. */
  intL neg = convert_intL(s->area2 < 0);
  intL ox1 = select(sx[1], sx[2], neg), oy1 = select(sy[1], sy[2], neg);
  intL ox2 = select(sx[2], sx[1], neg), oy2 = select(sy[2], sy[1], neg);
  longL area = select(s->area2, -s->area2, convert_longL(neg));
  floatL z[3];
  for (int k = 0; k < 3; ++k)
    z[k] = view->orthographic ? v->D[k] : 1.0f / v->W[k];
  r->z[0] = z[0];
  r->z[1] = select(z[1], z[2], neg);
  r->z[2] = select(z[2], z[1], neg);
  r->min_x = (min(min(sx[0], sx[1]), sx[2]) - CLR_SAMPLE_CENTER + CLR_SUBPIXEL_SIZE - 1) >> CLR_SUBPIXEL_LOG2;
  r->min_y = (min(min(sy[0], sy[1]), sy[2]) - CLR_SAMPLE_CENTER + CLR_SUBPIXEL_SIZE - 1) >> CLR_SUBPIXEL_LOG2;
  r->max_x = (max(max(sx[0], sx[1]), sx[2]) - CLR_SAMPLE_CENTER) >> CLR_SUBPIXEL_LOG2;
  r->max_y = (max(max(sy[0], sy[1]), sy[2]) - CLR_SAMPLE_CENTER) >> CLR_SUBPIXEL_LOG2;
  r->min_x = max(r->min_x, 0);
  r->min_y = max(r->min_y, 0);
  r->max_x = min(r->max_x, (int)view->width - 1);
  r->max_y = min(r->max_y, (int)view->height - 1);
  r->emit = drawn & (r->min_x <= r->max_x) & (r->min_y <= r->max_y);
  intL ntl[3];
  ntl[0] = edge_lanes(ox1, oy1, ox2, oy2, &r->a[0], &r->b[0], &r->c[0]);
  ntl[1] = edge_lanes(ox2, oy2, sx[0], sy[0], &r->a[1], &r->b[1], &r->c[1]);
  ntl[2] = edge_lanes(sx[0], sy[0], ox1, oy1, &r->a[2], &r->b[2], &r->c[2]);
  /* Small: |E| <= 2 * 256^2 * S * (S + 16) < 2^31 over the triangle's bounding
     box widened by a tile, for S = CLR_SMALL_TRI_SAMPLES. */
  intL extent = max(max(max(sx[0], sx[1]), sx[2]) - min(min(sx[0], sx[1]), sx[2]),
                    max(max(sy[0], sy[1]), sy[2]) - min(min(sy[0], sy[1]), sy[2]));
  intL small = small_ok & (extent <= (intL)(CLR_SMALL_TRI_SAMPLES * CLR_SUBPIXEL_SIZE));
  intL back = convert_intL(s->area2 > 0);
  r->bias = (as_uintL(ntl[0]) & 1u) | ((as_uintL(ntl[1]) & 1u) << 1) | ((as_uintL(ntl[2]) & 1u) << 2) |
            (as_uintL(back) & CLR_RASTER_BACK) | (as_uintL(small) & CLR_RASTER_SMALL);
  r->inv_area = 1.0f / fixed_to_floatL(area);
  r->tri_id = tri_id;
  r->sort_depth = fmax(sort_depth, 0.0f);
}

/* Writes the emitted lanes' records from setup_tris[slot] on, in lane order;
 * records past the capacity are dropped (counted by the caller: the host
 * grows setup_tris and renders again). */
CLR_INLINE void store_raster_tris_lanes(const RasterTriL* r, uint slot, __global clr_RasterTri* setup_tris,
                                        uint capacity) {
  int emit[CLR_LANES], a[3][CLR_LANES], b[3][CLR_LANES], c_hi[3][CLR_LANES];
  uint c_lo[3][CLR_LANES];
  float z[3][CLR_LANES], inv_area[CLR_LANES], sort_depth[CLR_LANES];
  int min_x[CLR_LANES], min_y[CLR_LANES], max_x[CLR_LANES], max_y[CLR_LANES];
  uint tri_id[CLR_LANES], bias[CLR_LANES];
  vstoreL(r->emit, 0, emit);
  for (int e = 0; e < 3; ++e) {
    vstoreL(r->a[e], 0, a[e]);
    vstoreL(r->b[e], 0, b[e]);
    vstoreL(convert_uintL(as_ulongL(r->c[e]) & 0xffffffffUL), 0, c_lo[e]);
    vstoreL(convert_intL(r->c[e] >> 32), 0, c_hi[e]);
    vstoreL(r->z[e], 0, z[e]);
  }
  vstoreL(r->inv_area, 0, inv_area);
  vstoreL(r->min_x, 0, min_x);
  vstoreL(r->min_y, 0, min_y);
  vstoreL(r->max_x, 0, max_x);
  vstoreL(r->max_y, 0, max_y);
  vstoreL(r->tri_id, 0, tri_id);
  vstoreL(r->bias, 0, bias);
  vstoreL(r->sort_depth, 0, sort_depth);
  for (int k = 0; k < CLR_LANES; ++k) {
    if (!emit[k])
      continue;
    uint dst = slot++;
    if (dst >= capacity)
      continue;
    __global clr_RasterTri* t = setup_tris + dst; /* in field order: the record's two lines fill in turn */
    for (int e = 0; e < 3; ++e)
      t->a[e] = a[e][k];
    for (int e = 0; e < 3; ++e)
      t->b[e] = b[e][k];
    for (int e = 0; e < 3; ++e)
      t->c_lo[e] = c_lo[e][k];
    for (int e = 0; e < 3; ++e)
      t->c_hi[e] = c_hi[e][k];
    for (int e = 0; e < 3; ++e)
      t->z[e] = z[e][k];
    t->inv_area = inv_area[k];
    t->min_x = min_x[k];
    t->min_y = min_y[k];
    t->max_x = max_x[k];
    t->max_y = max_y[k];
    t->tri_id = tri_id[k];
    t->bias = bias[k];
    t->sort_key = as_uint(sort_depth[k]);
    t->pad_ = 0u;
  }
}

CLR_INLINE uint popcount_lanes(intL m) {
  return (uint)clr_hsum(m & 1);
}

/* ---- the common case: triangles inside the guard band, in lanes ---------- */

/* The clip record (X, Y, W, D: 16 bytes, adjacent in vtx) of vertex v per
 * lane: one 16-byte load per lane, transposed into the four components,
 * instead of four gathers (most of this kernel's time was in them). */
CLR_INLINE void gather_clip_record(__global const float* vtx, uintL v, floatL* X, floatL* Y, floatL* W, floatL* D) {
  CLR_LOAD_RECORDS(r, vtx + CLR_VTX_AT(CLR_VTX_X, 0, 0), v);
  *X = CLR_RECORD_LANES(r, x);
  *Y = CLR_RECORD_LANES(r, y);
  *W = CLR_RECORD_LANES(r, z);
  *D = CLR_RECORD_LANES(r, w);
}

CLR_INLINE intL inside_guard(const VertsL* v, int k, const clr_ViewParams* view) {
  float w = (float)view->width, h = (float)view->height;
  return v->D[k] >= view->near && v->X[k] + CLR_GUARD_PIXELS * v->W[k] >= 0.0f &&
         (w + CLR_GUARD_PIXELS) * v->W[k] - v->X[k] >= 0.0f && v->Y[k] + CLR_GUARD_PIXELS * v->W[k] >= 0.0f &&
         (h + CLR_GUARD_PIXELS) * v->W[k] - v->Y[k] >= 0.0f;
}

/* True where all three vertices are outside one of the view's planes. */
CLR_INLINE intL outside_view_lanes(const VertsL* v, const clr_ViewParams* view) {
  float w = (float)view->width, h = (float)view->height;
  intL o = v->D[0] < view->near && v->D[1] < view->near && v->D[2] < view->near;
  o |= v->D[0] > view->far && v->D[1] > view->far && v->D[2] > view->far;
  o |= v->X[0] < 0.0f && v->X[1] < 0.0f && v->X[2] < 0.0f;
  o |= v->X[0] > w * v->W[0] && v->X[1] > w * v->W[1] && v->X[2] > w * v->W[2];
  o |= v->Y[0] < 0.0f && v->Y[1] < 0.0f && v->Y[2] < 0.0f;
  o |= v->Y[0] > h * v->W[0] && v->Y[1] > h * v->W[1] && v->Y[2] > h * v->W[2];
  return o;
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

/* ---- the rare case: triangles that need clipping, one at a time --------- */

CLR_INLINE float4 load_clip_vertex(__global const float* vtx, uint stride, uint v) {
  return (float4)(vtx[CLR_VTX_AT(CLR_VTX_X, v, stride)], vtx[CLR_VTX_AT(CLR_VTX_Y, v, stride)],
                  vtx[CLR_VTX_AT(CLR_VTX_W, v, stride)], vtx[CLR_VTX_AT(CLR_VTX_D, v, stride)]);
}

/* det [X; Y; W] of the three vertices: < 0 for a front face, valid for any w. */
CLR_INLINE real homogeneous_det(float4 v0, float4 v1, float4 v2) {
  real3 c0 = (real3)(v0.x, v0.y, v0.z), c1 = (real3)(v1.x, v1.y, v1.z), c2 = (real3)(v2.x, v2.y, v2.z);
  return dot(c0, cross(c1, c2));
}

/* Pieces of clipped triangles, CLR_LANES at a time, for raster_tris_lanes: each
 * with its triangle's id, centroid depth and facing (the sign its snapped
 * area must have: a piece with the other sign or none vanished in snapping). */
typedef struct ClipPieces {
  float X[3][CLR_LANES], Y[3][CLR_LANES], W[3][CLR_LANES], D[3][CLR_LANES];
  uint tri_id[CLR_LANES];
  float sort_depth[CLR_LANES];
  int front_sign[CLR_LANES];
  int n;
} ClipPieces;

CLR_INLINE void piece_lanes(const ClipPieces* p, VertsL* v) {
  for (int k = 0; k < 3; ++k) {
    v->X[k] = vloadL(0, p->X[k]);
    v->Y[k] = vloadL(0, p->Y[k]);
    v->W[k] = vloadL(0, p->W[k]);
    v->D[k] = vloadL(0, p->D[k]);
  }
}

CLR_INLINE void add_piece(ClipPieces* p, float4 v0, float4 v1, float4 v2, uint tri_id, float sort_depth,
                          int front_sign) {
  float4 v[3] = {v0, v1, v2};
  for (int k = 0; k < 3; ++k) {
    p->X[k][p->n] = v[k].x;
    p->Y[k][p->n] = v[k].y;
    p->W[k][p->n] = v[k].z;
    p->D[k][p->n] = v[k].w;
  }
  p->tri_id[p->n] = tri_id;
  p->sort_depth[p->n] = sort_depth;
  p->front_sign[p->n] = front_sign;
  ++p->n;
}

/* Sets up and writes the pieces (their slots taken with one atomic). Out of
 * line: the rare path's one copy of raster_tris_lanes, whatever calls it. */
__attribute__((noinline)) void emit_pieces(ClipPieces* p, const clr_ViewParams* view,
                                           __global clr_RasterTri* setup_tris,
                                           volatile __global clr_Counters* counters) {
  VertsL v;
  SnappedL s;
  piece_lanes(p, &v);
  snap_lanes(&v, &s);
  intL valid = CLR_LANE_INDEX < (intL)p->n;
  intL back = vloadL(0, p->front_sign) > 0;
  intL drawn = valid & convert_intL(s.area2 != 0) & (convert_intL(s.area2 > 0) == back);
  RasterTriL r;
  raster_tris_lanes(&v, &s, drawn, (intL)0, vloadL(0, p->tri_id), vloadL(0, p->sort_depth), view, &r);
  uint n = popcount_lanes(r.emit);
  if (n)
    store_raster_tris_lanes(&r, atomic_add(&counters->raster_tris, n), setup_tris, view->raster_capacity);
  p->n = 0;
}

/* The snapped doubled area of one triangle (snap_lanes's, in every lane). */
CLR_INLINE long snapped_area(float4 v0, float4 v1, float4 v2) {
  float4 c[3] = {v0, v1, v2};
  VertsL v;
  for (int k = 0; k < 3; ++k) {
    v.X[k] = (floatL)c[k].x;
    v.Y[k] = (floatL)c[k].y;
    v.W[k] = (floatL)c[k].z;
    v.D[k] = (floatL)c[k].w;
  }
  SnappedL s;
  snap_lanes(&v, &s);
  return s.area2.s0;
}

/* Triangle `tri`, which needs clipping (or has a NaN coordinate, which passes
 * every plane test here: set up as unclipped ones are): culled, or its pieces
 * added to `p`, a full batch emitted first. */
CLR_INLINE void clip_triangle_pieces(uint tri, __global const uint4* tris, __global const clr_ObjectXform* xforms,
                                     __global const float* vtx, uint stride, const clr_ViewParams* view, ClipPieces* p,
                                     uint* n_culled, uint* n_clipped, __global clr_RasterTri* setup_tris,
                                     volatile __global clr_Counters* counters) {
  uint4 t = tris[tri];
  float4 v0 = load_clip_vertex(vtx, stride, t.x), v1 = load_clip_vertex(vtx, stride, t.y),
         v2 = load_clip_vertex(vtx, stride, t.z);
  float w = (float)view->width, h = (float)view->height;
  bool inside = clip_inside_all(v0, view->near, w, h) && clip_inside_all(v1, view->near, w, h) &&
                clip_inside_all(v2, view->near, w, h);
  real det = homogeneous_det(v0, v1, v2);
  if (inside) { /* the snapped area decides facing, as for unclipped triangles */
    long area2 = snapped_area(v0, v1, v2);
    det = area2 == 0 ? 0 : (area2 > 0 ? fabs(det) : -fabs(det));
  }
  bool back_face = det > 0;
  if (det == 0 || (back_face && xforms[t.w].cull_back)) {
    ++*n_culled;
    return;
  }
  int front_sign = back_face ? 1 : -1;
  float sort_depth = (v0.w + v1.w + v2.w) * (1.0f / 3.0f); /* centroid view depth */
  float4 poly[CLR_MAX_CLIP_VERTS];
  int n = 3;
  poly[0] = v0, poly[1] = v1, poly[2] = v2;
  if (!inside) {
    ++*n_clipped;
    n = clip_triangle(v0, v1, v2, view->near, w, h, poly);
  }
  for (int i = 1; i + 1 < n; ++i) {
    if (p->n == CLR_LANES)
      emit_pieces(p, view, setup_tris, counters);
    add_piece(p, poly[0], poly[i], poly[i + 1], tri, sort_depth, front_sign);
  }
}

/* The lanes of `to_clip`, triangles first + k: out of line, so the rare path
 * keeps its memory and code out of the kernel's common one. */
__attribute__((noinline)) void setup_clipped(intL to_clip, uint first, __global const uint4* tris,
                                             __global const clr_ObjectXform* xforms, __global const float* vtx,
                                             uint stride, const clr_ViewParams* view,
                                             __global clr_RasterTri* setup_tris,
                                             volatile __global clr_Counters* counters) {
  int c[CLR_LANES];
  vstoreL(to_clip, 0, c);
  ClipPieces pieces = {0}; /* lanes past the last piece are set up too (masked off) */
  uint n_culled = 0, n_clipped = 0;
  for (int k = 0; k < CLR_LANES; ++k)
    if (c[k])
      clip_triangle_pieces(first + k, tris, xforms, vtx, stride, view, &pieces, &n_culled, &n_clipped, setup_tris,
                           counters);
  if (pieces.n)
    emit_pieces(&pieces, view, setup_tris, counters);
  if (n_culled)
    atomic_add(&counters->culled, n_culled);
  if (n_clipped)
    atomic_add(&counters->clipped, n_clipped);
}

/* ---- the kernel ---------------------------------------------------------- */

/* The fast path of one work-item's CLR_LANES triangles: their records in r
 * and their counts. A block whose lanes are all skipped (e.g. casters a
 * cube-map face does not see, view_layout.cpp) gathers no vertex and counts
 * nothing. */
CLR_INLINE void setup_block(uint first, __global const uint4* tris, __global const clr_ObjectXform* xforms,
                            __global const float* vtx, const clr_ViewParams* view, RasterTriL* r, intL* outside,
                            intL* culled, intL* to_clip) {
  uintL tid = first + convert_uintL(CLR_LANE_INDEX);
  intL valid = tid < (uintL)view->tri_count;
  uintL tc = min(tid, (uintL)(max(view->tri_count, 1u) - 1));
  uintL obj = CLR_GATHER_U(tris, tc, w);
  intL active = valid & (CLR_GATHER_U(xforms, obj, skip) == 0u);
  *outside = *culled = *to_clip = r->emit = 0;
  if (!clr_any(active))
    return;
  uintL vi[3] = {CLR_GATHER_U(tris, tc, x), CLR_GATHER_U(tris, tc, y), CLR_GATHER_U(tris, tc, z)};
  intL cull_back = CLR_GATHER_U(xforms, obj, cull_back) != 0u;
  VertsL v;
  for (int k = 0; k < 3; ++k) {
    gather_clip_record(vtx, vi[k], &v.X[k], &v.Y[k], &v.W[k], &v.D[k]);
  }
  *outside = active & outside_view_lanes(&v, view);
  active &= !*outside;
  intL inside = inside_guard(&v, 0, view) & inside_guard(&v, 1, view) & inside_guard(&v, 2, view);
  *to_clip = active & !inside;
  intL fast = active & inside;
  /* Unclipped: the snapped area decides facing and degeneracy (as on GPUs),
     so facing agrees with the coverage the rasterizer computes. */
  SnappedL s;
  snap_lanes(&v, &s);
  intL back = convert_intL(s.area2 > 0);
  *culled = fast & (convert_intL(s.area2 == 0) | (back & cull_back));
  floatL sort_depth = (v.D[0] + v.D[1] + v.D[2]) * (1.0f / 3.0f);
  raster_tris_lanes(&v, &s, fast & !*culled, (intL)-1, tid, sort_depth, view, r);
}

__kernel void setup_triangles(CLR_PARAMS(setup_triangles)) {
  __local GroupCounts group;
  uint first = get_global_id(0) * CLR_LANES;
  /* Items past the last triangle (the grid is whole work-groups) take part
     in the group's counting with no lanes; every item reaches group_slots'
     barriers at the one call. */
  RasterTriL r;
  intL outside, culled, to_clip;
  setup_block(first, tris, xforms, vtx, &view, &r, &outside, &culled, &to_clip);
  uint n_emit = popcount_lanes(r.emit);
  uint slot = group_slots(&group, popcount_lanes(outside), popcount_lanes(culled), n_emit, counters);
  if (n_emit)
    store_raster_tris_lanes(&r, slot, setup_tris, view.raster_capacity);
  if (clr_any(to_clip))
    setup_clipped(to_clip, first, tris, xforms, vtx, stride, &view, setup_tris, counters);
}
