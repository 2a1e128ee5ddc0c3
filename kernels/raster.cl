/* raster.cl - coverage and depth per tile.
 * One work-item per tile, CLR_LANES samples of a row in vector lanes
 * (pocl-notes; a row is one or two such parts), the tile's rows in private arrays. Each
 * work-item walks the tile's triangle list (bin.cl), each triangle over the
 * rows of its bounding box only, keeping the minimum 64-bit depth|id key per
 * sample, so the nearest fragment wins, equal depths go to the lower triangle
 * id, and no result depends on thread timing or list order. The rows are
 * then merged into the visibility buffer. A tile belongs to one work-item,
 * so by default its rows are stored whole (every sample written:
 * no clear needed, no lock: measured faster, see docs/performance.md);
 * -DCLR_RASTER_SHARED_TILES instead merges with a test and an atomic min on
 * the key (the path for tiles whose list is split across work-groups; tested
 * to give the same image).
 * Variants: CLR_DEPTH_ONLY (shadow maps: 32-bit depth, no ids),
 * CLR_RASTER_MASK (planar shadows: ORs view.mask_bit into covered samples),
 * CLR_RASTER_STENCIL (shadow volumes: z-fail count against the scene's keys),
 * CLR_RASTER_COUNT (tests: counts how often each sample is covered).
 * CLR_ALPHA_MASK (visibility and depth-only views of scenes with cut-outs):
 * covered samples of masked triangles that fail the alpha test are dropped
 * before the depth test (lib/alpha_mask.clh).
 */
#include "clr_shared.h"
#include "lib/depth.clh"
#include "lib/raster_row.clh"
#include "lib/vec16.clh"
#ifdef CLR_ALPHA_MASK
#include "lib/alpha_mask.clh"
#else
typedef int AlphaMaskInputs; /* unused: no cut-outs in the scene */
#endif
/* Shadow maps and the camera's visibility buffer keep a word per tile
 * (tile_state): 0 when the tile's rows in the target hold only CLEAR, 1 when
 * they may hold keys (the host sets 1 for every tile of a new or re-laid-out
 * target). An empty tile already CLEAR is not stored again (a fast clear, as
 * GPUs keep per-tile clear flags). shade.cl reads every tile's keys as
 * before: testing the state there made the shadowed shading slower (the large
 * kernel's code changed around the early exit; docs/performance.md).
 * The other modes add to their targets and store every tile. */
#if !defined(CLR_RASTER_SHARED_TILES) && !defined(CLR_RASTER_COUNT) && !defined(CLR_RASTER_MASK) &&                    \
    !defined(CLR_RASTER_STENCIL)
#define CLR_TILE_STATE 1
#endif
#pragma OPENCL EXTENSION cl_khr_int64_base_atomics : enable
#pragma OPENCL EXTENSION cl_khr_int64_extended_atomics : enable

/* The target's element type (the kernel's `target` argument). */
#if defined(CLR_DEPTH_ONLY) || defined(CLR_RASTER_COUNT) || defined(CLR_RASTER_MASK)
typedef uint clr_raster_target;
#elif defined(CLR_RASTER_STENCIL)
typedef int clr_raster_target;
#else
typedef ulong clr_raster_target;
#endif

/* The nearest-key modes' keys: 32-bit depth (shadow maps) or 64-bit depth|id. */
#if defined(CLR_DEPTH_ONLY)
typedef uint clr_key;
typedef uintL keyL;
#define KEY_CLEAR ((uintL)CLR_DEPTH_CLEAR)
#define KEY_TAKE(m) convert_intL(m)
#define key_atomic_min atomic_min
#else
typedef ulong clr_key;
typedef ulongL keyL;
#define KEY_CLEAR ((ulongL)CLR_KEY_CLEAR)
#define KEY_TAKE(m) (m)
#define key_atomic_min atom_min
#endif

/* Writes one row's nearest keys into the target: for tiles owned by one
 * work-item, a plain store; for shared tiles, a merge (test first, atomic
 * only where nearer). */
CLR_INLINE void raster_store_row(__global clr_key* dst, keyL best) {
#if defined(CLR_DEPTH_ONLY) && defined(__clang__)
  /* A shadow map's face (16 MiB at 2048^2) is not read again by this pass:
     streaming stores skip reading each line for ownership first. Rows are
     whole CLR_LANES-texel blocks at 64-byte-aligned offsets (sub-buffers). */
  __builtin_nontemporal_store(best, (__global keyL*)dst);
#else
  vstoreL(best, 0, dst);
#endif
}
CLR_INLINE void raster_merge_row(volatile __global clr_key* dst, keyL best) {
  keyL cur = vloadL(0, (__global clr_key*)dst);
  if (!clr_any(best < cur))
    return;
  clr_key b[CLR_LANES];
  vstoreL(best, 0, b);
  for (int k = 0; k < CLR_LANES; ++k)
    if (b[k] < dst[k])
      key_atomic_min(dst + k, b[k]);
}

/* A tile row is CLR_BLOCK_PARTS parts of CLR_LANES samples (one part at 16
 * lanes, two at 8); the tile's parts are its rows' parts in order. */
#define CLR_TILE_PARTS (CLR_TILE_H * CLR_BLOCK_PARTS)
#define PART_ROW(q) ((q) / CLR_BLOCK_PARTS)
#define PART_X(q) (((q) % CLR_BLOCK_PARTS) * CLR_LANES)

/* Rasterises tile `tile`: its rows stored whole (or merged, counted,
 * masked); returns how many covered samples were tested. */
CLR_INLINE uint raster_tile(uint tile, __global const clr_RasterTri* setup_tris, clr_ViewParams view,
                            __global const uint* tile_offsets, __global const uint* bin_tri_ids,
                            volatile __global clr_raster_target* target, uint pitch, __global const ulong* scene_vis,
                            __global uint* tile_state, const AlphaMaskInputs* alpha_in) {
  int tx = (int)(tile % view.tiles_x), ty = (int)(tile / view.tiles_x);
  int y0 = ty << CLR_TILE_H_LOG2;
  int x0 = tx << CLR_TILE_W_LOG2;
  uint begin = tile_offsets[tile];
  uint end = min(tile_offsets[tile + 1], view.bin_capacity);
#ifdef CLR_TILE_STATE
  /* An empty tile whose rows already hold only CLEAR (from the last build of
     this face, the last frame of this camera) is left as it is: a map's empty
     tiles (the sky half of a cube map's faces) were most of its raster time,
     1 KiB of stores each, and the background a quarter of a frame's. */
  if (begin >= end && tile_state[tile] == 0u)
    return 0u;
#endif
  intL covered = 0;
  /* One work-item per tile, its row parts in private arrays: a triangle
     visits only the rows of its bounding box (small triangles span a few). */
#if defined(CLR_RASTER_MASK)
  intL any_cover[CLR_TILE_PARTS];
  for (int q = 0; q < CLR_TILE_PARTS; ++q)
    any_cover[q] = 0;
#elif defined(CLR_RASTER_STENCIL)
  intL count[CLR_TILE_PARTS];
  /* The visible surface's distance key per lane; volume faces at or behind it count. */
  uintL scene_hi[CLR_TILE_PARTS];
  for (int q = 0; q < CLR_TILE_PARTS; ++q) {
    count[q] = 0;
    scene_hi[q] = convert_uintL(vloadL(0, scene_vis + (size_t)(y0 + PART_ROW(q)) * pitch + x0 + PART_X(q)) >> 32);
  }
#elif !defined(CLR_RASTER_COUNT)
  keyL best[CLR_TILE_PARTS];
  for (int q = 0; q < CLR_TILE_PARTS; ++q)
    best[q] = KEY_CLEAR;
#endif
  for (uint i = begin; i < end; ++i) {
    prefetch_ahead(setup_tris, bin_tri_ids, i, end);
    __global const clr_RasterTri* t = setup_tris + bin_tri_ids[i];
    int r0 = max(t->min_y - y0, 0), r1 = min(t->max_y - y0, CLR_TILE_H - 1);
#if CLR_BLOCK_PARTS > 1
    /* The parts of a row the triangle's bounding box reaches. */
    int p0 = max(t->min_x - x0, 0) / CLR_LANES, p1 = min(t->max_x - x0, CLR_TILE_W - 1) / CLR_LANES;
#else
    const int p0 = 0, p1 = 0;
#endif
#if !defined(CLR_RASTER_COUNT) && !defined(CLR_RASTER_MASK) && !defined(CLR_RASTER_STENCIL) && !defined(CLR_DEPTH_ONLY)
    ulong id = (ulong)(t->tri_id | ((t->bias & CLR_RASTER_BACK) ? CLR_KEY_BACK_BIT : 0u));
#endif
#ifdef CLR_ALPHA_MASK
    AlphaMaskTri alpha_tri = alpha_mask_tri(alpha_in, t->tri_id);
#endif
    for (int r = r0; r <= r1; ++r) {
      int y = y0 + r;
      for (int p = p0; p <= p1; ++p) {
        int q = r * CLR_BLOCK_PARTS + p, xp = x0 + p * CLR_LANES;
        floatL z_row = 0.0f;
        longL mask = raster_row(t, xp, sample_subpixel(y), &z_row);
        if (!clr_any(mask))
          continue;
#if defined(CLR_RASTER_COUNT)
        int c[CLR_LANES];
        vstoreL(convert_intL(mask), 0, c);
        for (int k = 0; k < CLR_LANES; ++k)
          if (c[k])
            atomic_inc(target + (size_t)y * pitch + xp + k);
#elif defined(CLR_RASTER_MASK)
        any_cover[q] |= convert_intL(mask);
#elif defined(CLR_RASTER_STENCIL)
        /* No far plane here: back caps lie beyond everything by construction. */
        uintL hi = depth_key_hi(z_row, view.orthographic);
        intL counted = convert_intL(mask) & (hi >= scene_hi[q]);
        count[q] += select((intL)0, (t->bias & CLR_RASTER_BACK) ? (intL)1 : (intL)-1, counted);
#else
        floatL z = z_row;
        mask &= depth_within_far(z, &view);
#ifdef CLR_ALPHA_MASK
        if (alpha_tri.cutoff > 0.0f && clr_any(mask)) {
          floatL sample_x = convert_floatL((intL)xp + CLR_LANE_INDEX) + 0.5f;
          mask &= alpha_mask_keep(alpha_in, &alpha_tri, sample_x, (float)y + 0.5f);
        }
#endif
#ifdef CLR_DEPTH_ONLY
        keyL key = depth_key_hi(z, view.orthographic);
#else
        keyL key = (convert_ulongL(depth_key_hi(z, view.orthographic)) << 32) | (ulongL)id;
#endif
        best[q] = select(best[q], key, KEY_TAKE(mask & convert_longL(key < best[q])));
#endif
        covered -= convert_intL(mask);
      }
    }
  }
  for (int q = 0; q < CLR_TILE_PARTS; ++q) {
    size_t row = (size_t)(y0 + PART_ROW(q)) * pitch + x0 + PART_X(q);
#if defined(CLR_RASTER_STENCIL)
    /* The tile belongs to this work-item: a plain add (integer, so the count
       is the same in any order). */
    if (clr_any(count[q] != 0)) {
      __global int* dst = (__global int*)(target + row);
      vstoreL(vloadL(0, dst) + count[q], 0, dst);
    }
#elif defined(CLR_RASTER_MASK)
    if (clr_any(any_cover[q])) {
      __global uint* dst = (__global uint*)(target + row);
      vstoreL(vloadL(0, dst) | (as_uintL(any_cover[q]) & (uintL)view.mask_bit), 0, dst);
    }
#elif defined(CLR_RASTER_SHARED_TILES)
    raster_merge_row(target + row, best[q]);
#elif !defined(CLR_RASTER_COUNT)
    raster_store_row((__global clr_key*)(target + row), best[q]);
#endif
  }
#ifdef CLR_TILE_STATE
  tile_state[tile] = clr_any(covered != 0) ? 1u : 0u; /* 0: every row stored CLEAR */
#endif
  return (uint)clr_hsum(covered);
}

/* Fragments tested: one atomic per work-group. A locked add waits until every
 * store before it has drained, so one per tile stalled each work-item on its
 * tile's freshly written rows (docs/performance.md, section 4). */
CLR_INLINE void count_fragments(volatile __global clr_Counters* counters, __local uint* part, uint n) {
  part[get_local_id(0)] = n;
  barrier(CLK_LOCAL_MEM_FENCE);
  if (get_local_id(0) == 0) {
    uint sum = 0;
    for (uint i = 0; i < get_local_size(0); ++i)
      sum += part[i];
    if (sum)
      atomic_add(&counters->fragments, sum);
  }
}

__kernel void raster_tiles(CLR_PARAMS(raster_tiles)) {
  __local uint part[CLR_COUNT_GROUP_MAX];
  uint tile = get_global_id(0);
#ifdef CLR_ALPHA_MASK
  AlphaMaskInputs alpha_in = {mask_tris, mask_vtx, mask_vtx_stride, mask_tri_material,
                              mask_mats, mask_uvs, mask_mat_maps,   {mask_textures, mask_tex_levels, mask_tex_texels}};
#else
  AlphaMaskInputs alpha_in = 0;
#endif
  /* The grid is rounded up to whole work-groups: items past the last tile count 0. */
  uint n = tile < view.tiles_x * view.tiles_y ? raster_tile(tile, setup_tris, view, tile_offsets, bin_tri_ids, target,
                                                            pitch, scene_vis, tile_state, &alpha_in)
                                              : 0u;
  count_fragments(counters, part, n);
}
