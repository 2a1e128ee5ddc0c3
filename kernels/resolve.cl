/* resolve.cl - per sample: the nearest CLR_MAX_LAYERS fragments of the
 * linked list, sorted by (depth, triangle id), blended back to front over the
 * opaque colour with c = a*c_src + (1-a)*c_dst. Fragments beyond the K
 * nearest are folded into one layer behind them: opacity 1 - prod(1 - a_i),
 * colour the alpha-weighted mean (exact for one fragment or equal colours).
 * The fold sums in fixed point, so the result does not depend on the order
 * in which the atomics built the list. One work-item per sample.
 */
#include "clr_shared.h"

#ifndef CLR_MAX_LAYERS
#define CLR_MAX_LAYERS 16
#endif
#define FIXED_ONE 16777216.0f /* 2^24: fixed-point scale of the fold sums */

CLR_INLINE ulong sort_key(__global const clr_OitNode* n) {
  return ((ulong)n->depth_key << 32) | n->tri_id;
}

/* Folds node n into the order-independent tail sums. */
CLR_INLINE void fold(__global const clr_OitNode* n, long* log_t, long* sum_c, long* sum_a) {
  float a = clamp(n->alpha, 0.0f, 1.0f);
  *log_t += (long)(fmax(log2(fmax(1.0f - a, 1e-30f)), -100.0f) * FIXED_ONE);
  for (int k = 0; k < 3; ++k)
    sum_c[k] += (long)(a * n->rgb[k] * FIXED_ONE);
  *sum_a += (long)(a * FIXED_ONE);
}

__kernel void resolve_sort_blend(CLR_PARAMS(resolve_sort_blend)) {
  uint x = get_global_id(0), y = get_global_id(1);
  if (x >= pitch || y >= rows)
    return;
  size_t s = (size_t)y * pitch + x;
  uint head = heads[s];
  if (head == CLR_OIT_END)
    return;
  ulong key[CLR_MAX_LAYERS];
  uint idx[CLR_MAX_LAYERS];
  int count = 0;
  uint walked = 0; /* the list's length, for --stats */
  long log_t = 0, sum_c[3] = {0, 0, 0}, sum_a = 0;
  for (uint n = head; n != CLR_OIT_END && n < node_capacity; n = nodes[n].next) {
    ulong k = sort_key(nodes + n);
    ++walked;
    if (count == CLR_MAX_LAYERS) {
      if (k >= key[count - 1]) { /* farther than every kept fragment */
        fold(nodes + n, &log_t, sum_c, &sum_a);
        continue;
      }
      fold(nodes + idx[count - 1], &log_t, sum_c, &sum_a); /* the farthest kept one leaves */
      --count;
    }
    int i = count++;
    for (; i > 0 && key[i - 1] > k; --i) { /* insertion: nearest first */
      key[i] = key[i - 1];
      idx[i] = idx[i - 1];
    }
    key[i] = k;
    idx[i] = n;
  }
  if (walked > counters->oit_max_list) /* test first: most lists are not the longest */
    atomic_max(&counters->oit_max_list, walked);
  float3 c = (float3)(color[s], color[plane_stride + s], color[2 * plane_stride + s]);
  if (sum_a > 0) {
    float a_tail = 1.0f - exp2((float)log_t / FIXED_ONE);
    float3 c_tail = (float3)((float)sum_c[0], (float)sum_c[1], (float)sum_c[2]) / (float)sum_a;
    c = a_tail * c_tail + (1.0f - a_tail) * c;
  }
  for (int i = count - 1; i >= 0; --i) {
    __global const clr_OitNode* n = nodes + idx[i];
    float a = n->alpha;
    c = a * (float3)(n->rgb[0], n->rgb[1], n->rgb[2]) + (1.0f - a) * c;
  }
  color[s] = c.x;
  color[plane_stride + s] = c.y;
  color[2 * plane_stride + s] = c.z;
}
