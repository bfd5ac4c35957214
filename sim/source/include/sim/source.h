#pragma once
// A time-ordered stream of measurements: the simulator is one, each real-log
// player another. Nothing downstream knows which (DESIGN.md).

#include <optional>
#include <string>

#include "world/measurements.h"

namespace sim {

class MeasurementSource {
 public:
  virtual ~MeasurementSource() = default;
  // The next measurement; stamps never decrease. Nothing at the end.
  virtual std::optional<world::Measurement> next() = 0;
  // One line for logs and summary.json ("simulator: office", "carmen: intel-corrected.log").
  virtual std::string description() const = 0;
};

}  // namespace sim
