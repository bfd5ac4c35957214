#pragma once
// The localizer's estimate of where the robot was at a past stamp: the pose
// to pair a camera pixel with, taken at the pixel's capture stamp and not at
// "now" (DESIGN.md, "Time"). A camera with latency delivers its frame after
// the filter has seen the odometry (and perhaps a scan) of the robot's motion
// since the capture: at 0.5 m/s and 100 ms the estimate of now is 5 cm ahead
// along the path (issue 27, item 8).

#include <optional>

#include "localization/estimate.h"
#include "localization/mcl.h"

namespace scenarios {

// `filter`'s estimate moved back to `stamp` (seconds) by the odometry between
// `stamp` and the newest reading: each cluster's mean composed with
// newest⁻¹ ⊕ odometry(stamp), the odometry interpolated between the two
// readings around `stamp` (Mcl::odometry_at). Clusters, weights and
// covariances are the estimate's (a move by the odometry leaves them as they
// are, as for estimate() between updates), so the confidence test on the
// position spread reads the same belief.
//   - At or after the newest reading (no reading has come since the capture:
//     the stream is time-ordered, so the newest is at most one odometry
//     period before it), or without any odometry: the estimate as it is. No
//     extrapolation, as the filter's camera updates weigh such a frame.
//   - Older than the odometry the filter keeps (Mcl::kOdometryHistorySeconds):
//     nothing.
std::optional<localization::Estimate> estimate_at(const localization::Mcl& filter, double stamp);

}  // namespace scenarios
