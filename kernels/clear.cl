/* clear.cl - resets targets and counters at the start of a pass.
 * Kernels, not clEnqueueFillBuffer: PoCL's fill is single-threaded and 4.5x
 * slower for a framebuffer (pocl-notes section 2). CLR_LANES elements per work-item.
 */
#include "clr_shared.h"

__kernel void clear_u64(CLR_PARAMS(clear_u64)) {
  uint i = get_global_id(0);
  if (i < items)
    vstoreL((ulongL)value, i, dst);
}

__kernel void clear_u32(CLR_PARAMS(clear_u32)) {
  uint i = get_global_id(0);
  if (i < items)
    vstoreL((uintL)value, i, dst);
}
