#include "cameras/pair_collector.h"

namespace cameras {

bool PairCollector::offer(const CalibrationPair& pair) {
  if (full()) return false;
  if (!pairs_.empty() && (pair.world - pairs_.back().world).head<2>().norm() < params_.min_spacing_m) return false;
  pairs_.push_back(pair);
  return true;
}

}  // namespace cameras
