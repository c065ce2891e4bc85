// tuneMallocForLlvmpipe(): keep glibc from trimming the heap after every frame.
#include <malloc.h>

#include <gamecam/render/llvmpipe_tuning.h>

namespace gamecam::render {

bool tuneMallocForLlvmpipe() {
  constexpr int kTrimThreshold = 512 * 1024 * 1024;  // bytes
  constexpr int kTopPad = 64 * 1024 * 1024;          // bytes
  const bool trim = mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
  const bool pad = mallopt(M_TOP_PAD, kTopPad) == 1;
  return trim && pad;
}

}  // namespace gamecam::render
