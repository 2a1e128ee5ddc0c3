/* oit_insert.cl - transparent fragments into per-pixel linked lists.
 * The tile walk of lib/transparent_tile.clh over the transparent triangles: a
 * fragment nearer than the opaque surface (vis from raster.cl), shaded with
 * the full lighting model (shadows included), takes a node from the pool (one
 * atomic_add per triangle-row for all its lanes) and is linked in at its
 * sample's head with atomic_xchg. A
 * full pool drops the fragment but still counts it, so the host knows how
 * many it needs; nothing is dropped silently. resolve.cl sorts and blends.
 */
#include "lib/transparent_tile.clh"

__kernel void oit_insert(CLR_PARAMS(oit_insert)) {
  TransparentRow row = transparent_row(tile_offsets, vis, pitch, &view);
  ShadeInputs in;
  CLR_SHADE_INPUTS_INIT(in, row.offset);
  TransparentFragments f;
  while (next_transparent(&row, setup_tris, bin_tri_ids, &view, &f)) {
    clr_v3 c = shade_transparent(&row, &f, &view, &sp, &in);
    int keep[CLR_LANES];
    float r[CLR_LANES], g[CLR_LANES], b[CLR_LANES], a[CLR_LANES];
    uint h[CLR_LANES];
    vstoreL(f.keep, 0, keep);
    vstoreL(c.x, 0, r);
    vstoreL(c.y, 0, g);
    vstoreL(c.z, 0, b);
    vstoreL(f.alpha, 0, a);
    vstoreL(f.hi, 0, h);
    uint n = 0;
    for (int k = 0; k < CLR_LANES; ++k)
      n += keep[k] ? 1u : 0u;
    uint slot = atomic_add(&counters->oit_nodes, n);
    for (int k = 0; k < CLR_LANES; ++k) {
      if (!keep[k])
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
      o->tri_id = f.t->tri_id;
      o->next = atomic_xchg(heads + row.offset + k, node);
    }
  }
}
