/* oit_sorted.cl - transparency `sorted`: primitives blended back to front.
 * tile_sort: each tile's list of transparent triangles (bin.cl) sorted by the
 * original triangle's centroid view depth, farthest first (ties: higher
 * triangle id first, so the lower id ends in front, as in the visibility
 * buffer and the linked lists), with a heap sort per tile (one work-item per tile).
 * sorted_blend: the tile walk of lib/transparent_tile.clh in that order,
 * blending each fragment in front of the opaque surface over the shaded
 * opaque colour, c = a*c_src + (1-a)*c_dst. Exact for geometry that
 * neither intersects nor overlaps cyclically; cheap in memory (no lists).
 */
#include "lib/transparent_tile.clh"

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
  TransparentRow row = transparent_row(tile_offsets, vis, pitch, &view);
  ShadeInputs in;
  CLR_SHADE_INPUTS_INIT(in, row.offset);
  size_t offset = row.offset;
  clr_v3 dst = v3(vloadL(0, color + offset), vloadL(0, color + plane_stride + offset),
                  vloadL(0, color + 2 * plane_stride + offset));
  bool changed = false;
  TransparentFragments f;
  while (next_transparent(&row, setup_tris, bin_tri_ids, &view, &f)) {
    clr_v3 c = shade_transparent(&row, &f, &view, &sp, &in);
    floatL alpha = select((floatL)0.0f, f.alpha, f.keep);
    dst = v3_add(v3_scale(c, alpha), v3_scale(dst, 1.0f - alpha));
    changed = true;
  }
  if (!changed)
    return;
  vstoreL(dst.x, 0, color + offset);
  vstoreL(dst.y, 0, color + plane_stride + offset);
  vstoreL(dst.z, 0, color + 2 * plane_stride + offset);
}
