#include "scenarios/confidence.h"

#include <cmath>

namespace scenarios {

double position_spread(const localization::Estimate& estimate) {
  return std::sqrt(estimate.covariance(0, 0) + estimate.covariance(1, 1));
}

bool confident(const localization::Estimate& estimate, double max_spread) {
  return position_spread(estimate) <= max_spread;
}

}  // namespace scenarios
