/* oit_insert.cl - transparent fragments into per-pixel linked lists.
 * One work-group per tile, one work-item per row, over the tile list of the
 * transparent triangles (bin.cl). A fragment nearer than the opaque surface
 * (vis from raster.cl) is shaded with the full lighting model (shadows
 * included), takes a node from the pool (one atomic_add per triangle-row for
 * all its lanes) and is linked in at its sample's head with atomic_xchg. A
 * full pool drops the fragment but still counts it, so the host knows how
 * many it needs; nothing is dropped silently. resolve.cl sorts and blends.
 */
#include "lib/depth.clh"
#include "lib/raster_row.clh"
#include "lib/shade_sample.clh"

__kernel void oit_insert(CLR_PARAMS(oit_insert)) {
  uint tile = get_group_id(0);
  int tx = (int)(tile % view.tiles_x), ty = (int)(tile / view.tiles_x);
  int y = (ty << CLR_TILE_H_LOG2) + (int)get_local_id(0);
  int x0 = tx << CLR_TILE_W_LOG2;
  long ys = sample_subpixel(y);
  long16 xs = row_sample_x(x0);
  size_t offset = (size_t)y * pitch + x0;
  uint16 opaque = convert_uint16(vload16(0, vis + offset) >> 32);
  float16 sx = lane_sample_x((uint)x0), sy = (float16)((float)y + 0.5f);
  uint begin = tile_offsets[tile], end = min(tile_offsets[tile + 1], view.bin_capacity);
  for (uint i = begin; i < end; ++i) {
    prefetch_ahead(setup_tris, bin_tri_ids, i, end);
    __global const clr_RasterTri* t = setup_tris + bin_tri_ids[i];
    if (y < t->min_y || y > t->max_y)
      continue;
    float16 z = 0.0f;
    long16 cover = raster_row(t, x0, xs, ys, &z);
    if (!clr_any(cover))
      continue;
    uint16 hi = depth_key_hi(z, view.orthographic);
    /* In front of the nearest opaque surface (strictly: at equal depth the opaque one wins). */
    int16 keep = convert_int16(cover & depth_within_far(z, &view)) & (hi < opaque);
    if (!clr_any(keep))
      continue;
    uint16 tri = (uint16)t->tri_id;
    int16 back = (int16)((t->bias & CLR_RASTER_BACK) ? -1 : 0);
    ShadeInputs in;
    CLR_SHADE_INPUTS_INIT(in, offset, tri);
    float16 alpha;
    clr_v3 c = shade_block(tri, back, sx, sy, view_depth_from_z(z, view.orthographic), &view, &sp, &in, &alpha);
    int k_keep[16];
    float r[16], g[16], b[16], a[16];
    uint h[16];
    vstore16(keep, 0, k_keep);
    vstore16(c.x, 0, r);
    vstore16(c.y, 0, g);
    vstore16(c.z, 0, b);
    vstore16(alpha, 0, a);
    vstore16(hi, 0, h);
    uint n = 0;
    for (int k = 0; k < 16; ++k)
      n += k_keep[k] ? 1u : 0u;
    uint slot = atomic_add(&counters->oit_nodes, n);
    for (int k = 0; k < 16; ++k) {
      if (!k_keep[k])
        continue;
      uint node = slot++;
      if (node >= node_capacity)
        continue; /* counted above: the host grows the pool and renders again */
      __global clr_OitNode* o = nodes + node;
      o->rgb[0] = r[k];
      o->rgb[1] = g[k];
      o->rgb[2] = b[k];
      o->alpha = a[k];
      o->depth_key = h[k];
      o->tri_id = t->tri_id;
      o->next = atomic_xchg(heads + offset + k, node);
    }
  }
}
