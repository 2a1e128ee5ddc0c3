/* lighting_probe.cl - test probe (tests/kernels/test_lighting.cpp): evaluates
 * clr_light_contribution of lib/lighting.clh for arbitrary inputs, CLR_LANES
 * items per work-item, so the equation can be checked against a double-precision
 * host evaluation case by case. Not used by the renderer.
 */
#include "lib/lighting.clh"

/* items: 9 floats each (p.xyz, n.xyz, v.xyz, all view space), CLR_LANES-aligned count. */
__kernel void lighting_probe(__global const float* items, __global const uint* item_material,
                             __global const clr_Material* mats, __global const clr_Light* lights, uint light,
                             __global float* out, uint block_count) {
  uint block = get_global_id(0);
  if (block >= block_count)
    return;
  uintL i = (uintL)(block * CLR_LANES) + as_uintL(CLR_LANE_INDEX);
  uintL b = i * 9u;
  clr_v3 p = v3(CLR_GATHER_ARRAY(items, b), CLR_GATHER_ARRAY(items, b + 1u), CLR_GATHER_ARRAY(items, b + 2u));
  clr_v3 n = v3(CLR_GATHER_ARRAY(items, b + 3u), CLR_GATHER_ARRAY(items, b + 4u), CLR_GATHER_ARRAY(items, b + 5u));
  clr_v3 v = v3(CLR_GATHER_ARRAY(items, b + 6u), CLR_GATHER_ARRAY(items, b + 7u), CLR_GATHER_ARRAY(items, b + 8u));
  clr_MatL m = clr_material_gather(mats, vloadL(block, item_material));
  clr_v3 c = clr_light_contribution(lights + light, p, n, v, &m);
  vstoreL(c.x, block, out);
  vstoreL(c.y, block, out + block_count * CLR_LANES);
  vstoreL(c.z, block, out + 2 * block_count * CLR_LANES);
}
