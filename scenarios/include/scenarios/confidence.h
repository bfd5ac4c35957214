#pragma once
// When the localizer's estimate is trusted: its position spread, the root of
// the summed x and y variances of the heaviest cluster, against a bound.
// One rule for the estimate pose source of calibration (the collector and
// online calibration: at most kConfidentSpreadM) and for the run's
// convergence figure (confident_from_s: below kConvergedSpreadM).

#include "localization/estimate.h"

namespace scenarios {

// Metres: the estimate pose source pairs a pixel with the estimate only at
// or below this spread (CollectorParams, OnlineCalibrationParams).
constexpr double kConfidentSpreadM = 0.1;
// Metres: a scan counts towards confident_from_s below this spread (FitFigures).
constexpr double kConvergedSpreadM = 0.3;

// sqrt(var x + var y) of `estimate` (metres); NaN when the variances are.
double position_spread(const localization::Estimate& estimate);

// True when `estimate`'s position spread is at most `max_spread` (metres);
// a NaN spread is not.
bool confident(const localization::Estimate& estimate, double max_spread = kConfidentSpreadM);

}  // namespace scenarios
