/* bin.cl - binning: raster triangles into per-tile lists.
 * bin_count:   for each raster triangle, count it in every tile it overlaps
 *              (bounding box, then an exact edge test against the tile);
 *              wide triangles (a box of CLR_BIN_WIDE_TILES tiles or more) are
 *              only listed in bin_wide_ids for bin_count_wide.
 * bin_count_wide: the wide triangles' walks, each split by tile rows into
 *              CLR_BIN_WIDE_SPLIT parts on as many work-items.
 * bin_offsets: exclusive prefix sum of the counts (one work-item, serial: it
 *              is ~1 ns per tile, pocl-notes rule 5).
 * bin_scatter: the same walk, writing triangle indices into each tile's range;
 *              it takes each slot by counting the tile's counter back down,
 *              so every counter is 0 again when it ends: the next view or
 *              frame counts from there without a clear pass (the host clears
 *              the buffer only when it is allocated).
 * bin_scatter_wide: the same for the wide triangles.
 * Both take runs of consecutive single-tile triangles with one atomic a run.
 * The order inside a tile depends on thread timing; nothing downstream cares
 * (depth|id keys and (depth, id) sorts make every result order independent).
 */
#include "clr_shared.h"
#include "lib/fixed_point.clh"

#define BIN_COUNT 0
#define BIN_SCATTER 1

/* Walks the tiles of one raster triangle in its tile rows [ty0, ty1],
 * counting or scattering. */
CLR_INLINE void bin_walk_rows(uint tri, int ty0, int ty1, __global const clr_RasterTri* setup_tris,
                              const clr_ViewParams* view, volatile __global uint* tile_counts,
                              __global const uint* tile_offsets, __global uint* bin_tri_ids, int mode) {
  __global const clr_RasterTri* t = setup_tris + tri;
  int tx0 = t->min_x >> CLR_TILE_W_LOG2, tx1 = t->max_x >> CLR_TILE_W_LOG2;
  bool single = tx0 == tx1 && (t->min_y >> CLR_TILE_H_LOG2) == (t->max_y >> CLR_TILE_H_LOG2); /* a one-tile box */
  for (int ty = ty0; ty <= ty1; ++ty) {
    int y0 = max(ty << CLR_TILE_H_LOG2, t->min_y), y1 = min(((ty + 1) << CLR_TILE_H_LOG2) - 1, t->max_y);
    int rtx0 = tx0, rtx1 = tx1;
    if (!single && tx1 - tx0 > 1) { /* wide triangle: only the tiles its row band reaches */
      int k0, k1;
      if (!triangle_row_span(t, y0, y1, &k0, &k1))
        continue;
      rtx0 = k0 >> CLR_TILE_W_LOG2;
      rtx1 = k1 >> CLR_TILE_W_LOG2;
    }
    for (int tx = rtx0; tx <= rtx1; ++tx) {
      int x0 = max(tx << CLR_TILE_W_LOG2, t->min_x), x1 = min(((tx + 1) << CLR_TILE_W_LOG2) - 1, t->max_x);
      if (!single && !triangle_overlaps_rect(t, x0, y0, x1, y1))
        continue;
      uint tile = (uint)ty * view->tiles_x + (uint)tx;
      if (mode == BIN_COUNT) {
        atomic_inc(&tile_counts[tile]);
      } else {
        uint slot = tile_offsets[tile] + atomic_dec(&tile_counts[tile]) - 1u;
        if (slot < view->bin_capacity)
          bin_tri_ids[slot] = tri;
      }
    }
  }
}

/* The whole walk of one raster triangle. */
CLR_INLINE void bin_walk(uint tri, __global const clr_RasterTri* setup_tris, const clr_ViewParams* view,
                         volatile __global uint* tile_counts, __global const uint* tile_offsets,
                         __global uint* bin_tri_ids, int mode) {
  __global const clr_RasterTri* t = setup_tris + tri;
  bin_walk_rows(tri, t->min_y >> CLR_TILE_H_LOG2, t->max_y >> CLR_TILE_H_LOG2, setup_tris, view, tile_counts,
                tile_offsets, bin_tri_ids, mode);
}

/* A wide triangle: its box spans CLR_BIN_WIDE_TILES tiles or more over two
 * tile rows or more. Walked alone by the work-item of its run, it kept one
 * thread busy after the other had finished: a floor's two triangles at
 * 3840 x 2160 span thousands of tiles each, and binning them took twice as long as
 * split (docs/performance.md, "Wide triangles' binning shared out"). Its walk
 * is split by tile rows over CLR_BIN_WIDE_SPLIT work-items instead. */
#ifndef CLR_BIN_WIDE_TILES
#define CLR_BIN_WIDE_TILES 64
#endif
CLR_INLINE bool is_wide(__global const clr_RasterTri* t) {
  int cols = (t->max_x >> CLR_TILE_W_LOG2) - (t->min_x >> CLR_TILE_W_LOG2) + 1;
  int rows = (t->max_y >> CLR_TILE_H_LOG2) - (t->min_y >> CLR_TILE_H_LOG2) + 1;
  return rows > 1 && cols * rows >= CLR_BIN_WIDE_TILES;
}

/* bin_count lists each wide triangle (the first CLR_BIN_WIDE_MAX of them;
 * it walks any more itself) for the wide kernels. */
CLR_INLINE bool list_wide(uint tri, __global uint* bin_wide_ids, volatile __global clr_Counters* counters) {
  uint slot = atomic_inc(&counters->bin_wide);
  if (slot >= CLR_BIN_WIDE_MAX)
    return false;
  bin_wide_ids[slot] = tri;
  return true;
}

/* bin_scatter skips exactly the triangles bin_count listed: all wide ones
 * unless the list overflowed, then those found in it. */
CLR_INLINE bool was_listed_wide(uint tri, __global const uint* bin_wide_ids, volatile __global clr_Counters* counters) {
  uint n = counters->bin_wide;
  if (n <= CLR_BIN_WIDE_MAX)
    return true;
  for (uint k = 0; k < CLR_BIN_WIDE_MAX; ++k)
    if (bin_wide_ids[k] == tri)
      return true;
  return false;
}

CLR_INLINE uint raster_tri_count(const clr_ViewParams* view, volatile __global clr_Counters* counters) {
  return min(counters->raster_tris, view->raster_capacity);
}

/* The passes read each record's bounding box in order, but the hardware
 * prefetcher does not run far enough ahead of two threads striding 96-byte
 * records (docs/performance.md, section 4): fetch the box CLR_BIN_PREFETCH
 * records ahead. */
#define CLR_BIN_PREFETCH 16
CLR_INLINE void prefetch_bbox(__global const clr_RasterTri* setup_tris, uint tri, uint n) {
#if defined(__clang__)
  if (tri + CLR_BIN_PREFETCH < n)
    __builtin_prefetch((__global const void*)&setup_tris[tri + CLR_BIN_PREFETCH].min_x);
#endif
}

/* This work-item's triangles: [*first, *end) of the n raster triangles.
 * The launch is sized for the capacity (the count is only known here), and
 * PoCL hands each thread a contiguous range of work-groups (half of them each,
 * when there are few): giving the first work-items the triangles gave them all
 * to the first range's thread while the other's groups found none (one core
 * did the pass; docs/performance.md, section 4). So the runs of
 * CLR_BIN_COUNT_TRIS triangles go to work-items spread evenly over the
 * launch (every stride-th one). */
CLR_INLINE void bin_tri_range(uint n, uint* first, uint* end) {
  uint runs = (n + CLR_BIN_COUNT_TRIS - 1) / CLR_BIN_COUNT_TRIS, item = (uint)get_global_id(0);
  uint stride = max((uint)get_global_size(0) / max(runs, 1u), 1u), run = item / stride;
  *first = *end = n;
  if (item % stride == 0 && run < runs) {
    *first = run * CLR_BIN_COUNT_TRIS;
    *end = min(*first + CLR_BIN_COUNT_TRIS, n);
  }
}

/* The one tile of a triangle that lies in a single tile, else CLR_NO_TILE. */
#define CLR_NO_TILE 0xffffffffu
CLR_INLINE uint single_tile(__global const clr_RasterTri* t, const clr_ViewParams* view) {
  int tx0 = t->min_x >> CLR_TILE_W_LOG2, tx1 = t->max_x >> CLR_TILE_W_LOG2;
  int ty0 = t->min_y >> CLR_TILE_H_LOG2, ty1 = t->max_y >> CLR_TILE_H_LOG2;
  return tx0 == tx1 && ty0 == ty1 ? (uint)ty0 * view->tiles_x + (uint)tx0 : CLR_NO_TILE;
}

/* Both kernels take CLR_BIN_COUNT_TRIS consecutive triangles per work-item.
 * Consecutive triangles of a mesh mostly fall into the same tile when they
 * are small (a shadow map of a big mesh: nearly all of them), so a run of
 * single-tile triangles in one tile takes one atomic on that tile's counter
 * for the whole run instead of one per triangle; larger triangles walk their
 * tiles one atomic per entry. The shared entry counter takes one atomic per
 * work-item; the entry total is summed by bin_offsets instead of a counter
 * every work-item would contend for (one shared address; docs/performance.md,
 * section 4). */
__kernel void bin_count(CLR_PARAMS(bin_count)) {
  uint n = raster_tri_count(&view, counters), first, end;
  bin_tri_range(n, &first, &end);
  uint run_tile = CLR_NO_TILE, run_len = 0;
  for (uint tri = first; tri < end; ++tri) {
    prefetch_bbox(setup_tris, tri, n);
    uint tile = single_tile(setup_tris + tri, &view);
    if (tile != run_tile && run_len) {
      atomic_add(&tile_counts[run_tile], run_len);
      run_len = 0;
    }
    if (tile != CLR_NO_TILE) {
      run_tile = tile;
      ++run_len;
    } else {
      run_tile = CLR_NO_TILE;
      if (!is_wide(setup_tris + tri) || !list_wide(tri, bin_wide_ids, counters))
        bin_walk(tri, setup_tris, &view, tile_counts, 0, 0, BIN_COUNT);
    }
  }
  if (run_len)
    atomic_add(&tile_counts[run_tile], run_len);
}

/* One work-item: tile_offsets[i] = sum of counts before i; the total is added
 * to the (triangle, tile) entry counter. */
__kernel void bin_offsets(CLR_PARAMS(bin_offsets)) {
  if (get_global_id(0) != 0)
    return;
  uint n = view.tiles_x * view.tiles_y, sum = 0;
  for (uint i = 0; i < n; ++i) {
    uint c = tile_counts[i];
    tile_offsets[i] = sum;
    sum += c;
  }
  tile_offsets[n] = sum;
  atomic_add(&counters->bin_entries, sum);
}

/* Scatter: a run of consecutive single-tile triangles in one tile reserves
 * its slots with one atomic (the counter counts down: the run takes the
 * run_len slots below its old value) and writes the run's (consecutive) ids. */
CLR_INLINE void scatter_run(uint run_tile, uint run_first, uint run_len, const clr_ViewParams* view,
                            volatile __global uint* tile_fill, __global const uint* tile_offsets,
                            __global uint* bin_tri_ids) {
  uint slot = tile_offsets[run_tile] + atomic_sub(&tile_fill[run_tile], run_len) - run_len;
  for (uint k = 0; k < run_len; ++k)
    if (slot + k < view->bin_capacity)
      bin_tri_ids[slot + k] = run_first + k;
}

__kernel void bin_scatter(CLR_PARAMS(bin_scatter)) {
  uint n = raster_tri_count(&view, counters), first, end;
  bin_tri_range(n, &first, &end);
  uint run_tile = CLR_NO_TILE, run_first = 0, run_len = 0;
  for (uint tri = first; tri < end; ++tri) {
    prefetch_bbox(setup_tris, tri, n);
    uint tile = single_tile(setup_tris + tri, &view);
    if (tile != run_tile && run_len) {
      scatter_run(run_tile, run_first, run_len, &view, tile_fill, tile_offsets, bin_tri_ids);
      run_len = 0;
    }
    if (tile != CLR_NO_TILE) {
      if (!run_len)
        run_first = tri;
      run_tile = tile;
      ++run_len;
    } else {
      run_tile = CLR_NO_TILE;
      if (!is_wide(setup_tris + tri) || !was_listed_wide(tri, bin_wide_ids, counters))
        bin_walk(tri, setup_tris, &view, tile_fill, tile_offsets, bin_tri_ids, BIN_SCATTER);
    }
  }
  if (run_len)
    scatter_run(run_tile, run_first, run_len, &view, tile_fill, tile_offsets, bin_tri_ids);
}

/* The wide triangles' walks: part p of listed triangle w covers its tile rows
 * [ty0 + p * rows / S, ty0 + (p + 1) * rows / S) for S = CLR_BIN_WIDE_SPLIT.
 * The parts are spread evenly over the launch, as bin_tri_range spreads the
 * runs (so both threads get some); a launch smaller than the parts loops. */
CLR_INLINE void bin_wide_parts(__global const clr_RasterTri* setup_tris, const clr_ViewParams* view,
                               volatile __global uint* tile_counts, __global const uint* tile_offsets,
                               __global uint* bin_tri_ids, __global const uint* bin_wide_ids,
                               volatile __global clr_Counters* counters, int mode) {
  uint parts = min(counters->bin_wide, (uint)CLR_BIN_WIDE_MAX) * CLR_BIN_WIDE_SPLIT;
  uint items = (uint)get_global_size(0), item = (uint)get_global_id(0);
  uint stride = max(items / max(parts, 1u), 1u);
  if (item % stride != 0)
    return;
  for (uint part = item / stride; part < parts; part += items / stride) {
    uint tri = bin_wide_ids[part / CLR_BIN_WIDE_SPLIT], p = part % CLR_BIN_WIDE_SPLIT;
    __global const clr_RasterTri* t = setup_tris + tri;
    int ty0 = t->min_y >> CLR_TILE_H_LOG2, rows = (t->max_y >> CLR_TILE_H_LOG2) - ty0 + 1;
    int r0 = ty0 + (int)p * rows / CLR_BIN_WIDE_SPLIT, r1 = ty0 + ((int)p + 1) * rows / CLR_BIN_WIDE_SPLIT - 1;
    if (r0 <= r1)
      bin_walk_rows(tri, r0, r1, setup_tris, view, tile_counts, tile_offsets, bin_tri_ids, mode);
  }
}

__kernel void bin_count_wide(CLR_PARAMS(bin_count_wide)) {
  bin_wide_parts(setup_tris, &view, tile_counts, 0, 0, bin_wide_ids, counters, BIN_COUNT);
}

__kernel void bin_scatter_wide(CLR_PARAMS(bin_scatter_wide)) {
  bin_wide_parts(setup_tris, &view, tile_fill, tile_offsets, bin_tri_ids, bin_wide_ids, counters, BIN_SCATTER);
}
