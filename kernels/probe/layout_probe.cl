/* layout_probe.cl - the device compiler's sizes and offsets of the shared
 * records (probe/layout_fields.h), in list order, for tests/kernels/test_layout.cpp.
 * Not used by the renderer. */
#include "clr_shared.h"
#include "probe/layout_fields.h"

__kernel void layout_probe(__global uint* out) {
  uint i = 0;
#define CLR_PROBE_SIZE(T) out[i++] = (uint)sizeof(T);
#define CLR_PROBE_OFFSET(T, f) out[i++] = (uint) __builtin_offsetof(T, f);
  CLR_LAYOUT_FIELDS(CLR_PROBE_SIZE, CLR_PROBE_OFFSET)
  out[i] = 0xFFFFFFFFu; /* the end */
}
