#pragma once
// Collecting calibration pairs as the robot drives through a camera's view
// (the paper's 3.2.2): each time the detector finds the marker, the pair
// (marker centre in the world, marker pixel) is kept when the marker is at
// least min_spacing_m from the last kept pair, until target_pairs are kept.
// The spacing keeps a robot that stands or crawls from filling the set with
// one point's noise.

#include <cstddef>
#include <vector>

#include "cameras/calibration.h"

namespace cameras {

struct PairCollectorParams {
  double min_spacing_m = 0.2;     // metres on the marker plane, from the last kept pair
  std::size_t target_pairs = 200;  // the camera is calibrated at this many
};

class PairCollector {
 public:
  explicit PairCollector(const PairCollectorParams& params = {}) : params_(params) {}
  // Keeps the pair when it is far enough from the last kept one and the
  // target is not reached yet; returns whether it was kept.
  bool offer(const CalibrationPair& pair);
  bool full() const { return pairs_.size() >= params_.target_pairs; }
  const std::vector<CalibrationPair>& pairs() const { return pairs_; }
  const PairCollectorParams& params() const { return params_; }

 private:
  PairCollectorParams params_;
  std::vector<CalibrationPair> pairs_;
};

}  // namespace cameras
