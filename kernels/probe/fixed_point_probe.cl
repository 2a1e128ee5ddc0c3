/* fixed_point_probe.cl - test probe (tests/kernels/test_fixed_point.cpp):
 * converts 64-bit fixed-point values to float with lib/fixed_point.clh's
 * fixed_to_floatL (the conversion the raster and setup use on this device)
 * and, where the device has doubles, with its AVX2 way through a double on
 * any CPU. CLR_LANES values per work-item. Not used by the renderer.
 */
#include "lib/fixed_point.clh"

__kernel void fixed_to_float_probe(__global const long* x, __global float* out, uint block_count) {
  uint block = get_global_id(0);
  if (block < block_count)
    vstoreL(fixed_to_floatL(vloadL(block, x)), block, out);
}

#ifdef cl_khr_fp64
__kernel void fixed_to_float_via_double_probe(__global const long* x, __global float* out, uint block_count) {
  uint block = get_global_id(0);
  if (block < block_count)
    vstoreL(fixed_to_floatL_via_double(vloadL(block, x)), block, out);
}
#endif
