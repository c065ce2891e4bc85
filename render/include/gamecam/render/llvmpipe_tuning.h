// Process-wide settings that keep Mesa's llvmpipe fast: call once at start-up.
#pragma once

namespace gamecam::render {

/// Stops glibc from returning memory to the kernel after every llvmpipe frame
/// (mallopt M_TRIM_THRESHOLD = 512 MiB, M_TOP_PAD = 64 MiB). Measured here:
/// without it ~30 % of the time goes to page faults and scenes render 3-4x
/// slower. Call before creating a backend. Idempotent; does not touch
/// LP_NUM_THREADS. Returns false if glibc rejected a setting.
bool tuneMallocForLlvmpipe();

}  // namespace gamecam::render
