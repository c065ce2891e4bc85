// The search's memory of probe answers, by direction.
#include "probe_memory.h"

namespace gamecam::detail {

void ProbeMemory::clear() {
  for (ProbeSample& s : samples_) s = ProbeSample{};
}

void ProbeMemory::add(int slot, const ProbeSample& sample) {
  if (slot >= 0 && slot < kProbeSlots) samples_[slot] = sample;
}

const ProbeSample* ProbeMemory::freshest(const Eigen::Vector3d& direction, double cosTolerance,
                                         double since) const {
  const ProbeSample* best = nullptr;
  for (const ProbeSample& s : samples_) {
    if (usable(s, direction, cosTolerance, since) && (!best || s.at > best->at)) best = &s;
  }
  return best;
}

}  // namespace gamecam::detail
