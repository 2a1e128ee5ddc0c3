/* fastmath_probe.cl - test probe (tests/kernels/test_fastmath.cpp): evaluates
 * the float16 helpers of lib/fastmath.clh on arbitrary inputs, 16 per
 * work-item. Not used by the renderer.
 */
#include "lib/fastmath.clh"

/* out = x^e with one exponent for all lanes (the repeated-squaring path when e is a small integer). */
__kernel void powr_uniform_probe(__global const float* x, float e, __global float* out, uint block_count) {
  uint block = get_global_id(0);
  if (block < block_count)
    vstore16(clr_powr_uniform(vload16(block, x), e), block, out);
}
