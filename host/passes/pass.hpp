// What every host pass is made of. A pass (host/passes/<stage>_pass.*) owns
// the kernels of one stage (kernels/<stage>.cl), bound by name from the
// stage's argument list (cl/kernel_args.hpp, kernels/clr_kernel_args.h),
// compiled once through the program cache with the feature plan's -D options,
// and enqueued through the launcher, which names every launch for timing and
// errors. It reads and writes the frame's buffers (render/frame_buffers.hpp)
// and does no per-pixel work on the host.
#pragma once

#include "cl/kernel_args.hpp"
#include "cl/launcher.hpp"
#include "cl/program_cache.hpp"
#include "render/feature_plan.hpp"
#include "render/frame_buffers.hpp"
