#include "scenarios/calibration_collector.h"

#include <stdexcept>

#include "scenarios/confidence.h"
#include "scenarios/estimate_at.h"

namespace scenarios {

CalibrationCollector::CalibrationCollector(const std::vector<std::string>& cameras, const CollectorParams& params,
                                           std::unique_ptr<localization::Mcl> localizer)
    : params_(params), localizer_(std::move(localizer)), pairs_(cameras, {params.pairs, params.marker_height}) {
  if (params_.pose_source == cameras::PoseSource::kEstimate && !localizer_)
    throw std::invalid_argument("calibration from the robot's estimate needs a localizer");
}

void CalibrationCollector::on_measurement(const world::Measurement& m) {
  if (const auto* gt = std::get_if<world::GroundTruth>(&m)) {
    if (gt->robot == 0) truth_.add(gt->stamp, gt->pose.translation());
    pairs_.retry(*this);  // the pixels before this reference pose
    return;
  }
  if (params_.pose_source != cameras::PoseSource::kEstimate) return;
  // The first robot's: the one whose marker calibrates the cameras.
  if (const auto* od = std::get_if<world::OdometryReading>(&m); od && od->robot == 0) localizer_->on_odometry(*od);
  else if (const auto* scan = std::get_if<world::LaserScan>(&m); scan && scan->robot == 0) localizer_->on_laser(*scan);
}

cameras::RobotPositions::At CalibrationCollector::at(double stamp) const {
  At out;
  if (params_.pose_source == cameras::PoseSource::kTruth) {
    // Interpolation needs the reference pose after the stamp; before the
    // first one there is nothing to interpolate from.
    if (!truth_.newest_stamp() || *truth_.newest_stamp() < stamp) {
      out.kind = At::Kind::kNotYet;
    } else if (const auto truth = truth_.at(stamp)) {
      out.kind = At::Kind::kKnown;
      out.position = *truth;
      out.truth = truth;
    }
    return out;
  }
  const std::optional<localization::Estimate> est = estimate_at(*localizer_, stamp);  // nothing: too old
  if (!est || !confident(*est, params_.max_position_sd_m)) {
    out.kind = At::Kind::kUnsure;
    return out;
  }
  out.kind = At::Kind::kKnown;
  out.position = est->pose.translation();
  out.truth = truth_.at(stamp);
  return out;
}

}  // namespace scenarios
