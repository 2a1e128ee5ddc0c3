/* fastmath_probe.cl - test probe (tests/kernels/test_fastmath.cpp): evaluates
 * the floatL helpers of lib/fastmath.clh on arbitrary inputs, 16 per
 * work-item. Not used by the renderer.
 */
#include "lib/fastmath.clh"

/* out = x^e with one exponent for all lanes (the repeated-squaring path when e is a small integer). */
__kernel void powr_uniform_probe(__global const float* x, float e, __global float* out, uint block_count) {
  uint block = get_global_id(0);
  if (block < block_count)
    vstoreL(clr_powr_uniform(vloadL(block, x), e), block, out);
}
