/* oit_sorted.cl - transparency `sorted`: primitives blended back to front.
 * tile_sort: each tile's list of transparent triangles (bin.cl) sorted by the
 * original triangle's centroid view depth, farthest first (ties: higher
 * triangle id first, so the lower id ends in front, as in the visibility
 * buffer and the linked lists), with a heap sort per tile (one work-item per tile).
 * sorted_blend: one work-group per tile, one work-item per row, walks that
 * order and blends each fragment in front of the opaque surface over the
 * shaded opaque colour, c = a*c_src + (1-a)*c_dst. Exact for geometry that
 * neither intersects nor overlaps cyclically; cheap in memory (no lists).
 */
#include "lib/depth.clh"
#include "lib/raster_row.clh"
#include "lib/shade_sample.clh"

/* Farther first; equal depths by descending triangle id (deterministic: the
 * lower id is drawn last, in front). */
CLR_INLINE bool draws_before(__global const clr_RasterTri* tris, uint a, uint b) {
  uint ka = tris[a].sort_key, kb = tris[b].sort_key;
  return ka != kb ? ka > kb : tris[a].tri_id > tris[b].tri_id;
}

CLR_INLINE void sift_down(__global uint* ids, __global const clr_RasterTri* tris, uint root, uint n) {
  for (;;) {
    uint child = 2 * root + 1;
    if (child >= n)
      return;
    if (child + 1 < n && draws_before(tris, ids[child], ids[child + 1]))
      ++child; /* the child that draws later */
    if (!draws_before(tris, ids[root], ids[child]))
      return;
    uint t = ids[root];
    ids[root] = ids[child];
    ids[child] = t;
    root = child;
  }
}

__kernel void tile_sort(CLR_PARAMS(tile_sort)) {
  uint tile = get_global_id(0);
  if (tile >= view.tiles_x * view.tiles_y)
    return;
  uint begin = min(tile_offsets[tile], view.bin_capacity);
  uint end = min(tile_offsets[tile + 1], view.bin_capacity);
  __global uint* ids = bin_tri_ids + begin;
  uint n = end - begin;
  for (uint i = n / 2; i-- > 0;)
    sift_down(ids, setup_tris, i, n);
  for (uint last = n; last-- > 1;) {
    uint t = ids[0];
    ids[0] = ids[last];
    ids[last] = t;
    sift_down(ids, setup_tris, 0, last);
  }
}

__kernel void sorted_blend(CLR_PARAMS(sorted_blend)) {
  uint tile = get_group_id(0);
  int tx = (int)(tile % view.tiles_x), ty = (int)(tile / view.tiles_x);
  int y = (ty << CLR_TILE_H_LOG2) + (int)get_local_id(0);
  int x0 = tx << CLR_TILE_W_LOG2;
  long ys = sample_subpixel(y);
  long16 xs = row_sample_x(x0);
  size_t offset = (size_t)y * pitch + x0;
  uint16 opaque = convert_uint16(vload16(0, vis + offset) >> 32);
  float16 sx = lane_sample_x((uint)x0), sy = (float16)((float)y + 0.5f);
  clr_v3 dst = v3(vload16(0, color + offset), vload16(0, color + plane_stride + offset),
                  vload16(0, color + 2 * plane_stride + offset));
  uint begin = tile_offsets[tile], end = min(tile_offsets[tile + 1], view.bin_capacity);
  bool changed = false;
  for (uint i = begin; i < end; ++i) {
    prefetch_ahead(setup_tris, bin_tri_ids, i, end);
    __global const clr_RasterTri* t = setup_tris + bin_tri_ids[i];
    if (y < t->min_y || y > t->max_y)
      continue;
    float16 z = 0.0f;
    long16 cover = raster_row(t, x0, xs, ys, &z);
    if (!clr_any(cover))
      continue;
    int16 keep = convert_int16(cover & depth_within_far(z, &view)) & (depth_key_hi(z, view.orthographic) < opaque);
    if (!clr_any(keep))
      continue;
    uint16 tri = (uint16)t->tri_id;
    int16 back = (int16)((t->bias & CLR_RASTER_BACK) ? -1 : 0);
    ShadeInputs in;
    CLR_SHADE_INPUTS_INIT(in, offset, tri);
    float16 alpha;
    clr_v3 c = shade_block(tri, back, sx, sy, view_depth_from_z(z, view.orthographic), &view, &sp, &in, &alpha);
    alpha = select((float16)0.0f, alpha, keep);
    dst = v3_add(v3_scale(c, alpha), v3_scale(dst, 1.0f - alpha));
    changed = true;
  }
  if (!changed)
    return;
  vstore16(dst.x, 0, color + offset);
  vstore16(dst.y, 0, color + plane_stride + offset);
  vstore16(dst.z, 0, color + 2 * plane_stride + offset);
}
