#include "scenarios/calibration_collector.h"

#include <cassert>
#include <cmath>
#include <stdexcept>

#include "scenarios/confidence.h"
#include "scenarios/estimate_at.h"

namespace scenarios {

std::string pose_source_name(PoseSource source) { return source == PoseSource::kTruth ? "truth" : "estimate"; }

std::optional<PoseSource> parse_pose_source(const std::string& name) {
  if (name == "truth") return PoseSource::kTruth;
  if (name == "estimate") return PoseSource::kEstimate;
  return std::nullopt;
}

CalibrationCollector::CalibrationCollector(const std::vector<std::string>& cameras, const CollectorParams& params,
                                           std::unique_ptr<localization::Mcl> localizer)
    : params_(params), localizer_(std::move(localizer)) {
  if (params_.pose_source == PoseSource::kEstimate && !localizer_)
    throw std::invalid_argument("calibration from the robot's estimate needs a localizer");
  for (const auto& id : cameras) {
    index_[id] = cameras_.size();
    cameras_.push_back({id, cameras::PairCollector(params_.pairs), {}, 0, 0, std::nullopt});
  }
}

void CalibrationCollector::on_measurement(const world::Measurement& m) {
  if (const auto* gt = std::get_if<world::GroundTruth>(&m)) {
    truth_.add(gt->stamp, gt->pose.translation());
    std::vector<Pending> waiting;
    for (const Pending& p : pending_) {
      if (p.stamp > gt->stamp) {
        waiting.push_back(p);
        continue;
      }
      // Before the first reference pose there is nothing to interpolate from: dropped.
      if (const auto truth = truth_at(p.stamp)) use(p.camera, p.stamp, p.pixel, *truth, truth);
    }
    pending_ = std::move(waiting);
    return;
  }
  if (params_.pose_source != PoseSource::kEstimate) return;
  if (const auto* od = std::get_if<world::OdometryReading>(&m)) localizer_->on_odometry(*od);
  else if (const auto* scan = std::get_if<world::LaserScan>(&m)) localizer_->on_laser(*scan);
}

std::optional<Eigen::Vector2d> CalibrationCollector::truth_at(double stamp) const { return truth_.at(stamp); }

void CalibrationCollector::on_pixel(const std::string& camera, double stamp, const Eigen::Vector2d& pixel) {
  const auto it = index_.find(camera);
  if (it == index_.end()) return;
  CameraObservations& obs = cameras_[it->second];
  ++obs.seen;
  if (params_.pose_source == PoseSource::kTruth) {
    if (truth_.newest_stamp() && *truth_.newest_stamp() >= stamp) {
      if (const auto truth = truth_at(stamp)) use(it->second, stamp, pixel, *truth, truth);
    } else {
      pending_.push_back({it->second, stamp, pixel});
    }
    return;
  }
  const std::optional<localization::Estimate> est = estimate_at(*localizer_, stamp);  // nothing: too old
  if (!est || !confident(*est, params_.max_position_sd_m)) {
    ++obs.unconfident;
    return;
  }
  use(it->second, stamp, pixel, est->pose.translation(), truth_at(stamp));
}

void CalibrationCollector::use(std::size_t camera, double stamp, const Eigen::Vector2d& pixel,
                               const Eigen::Vector2d& reference, const std::optional<Eigen::Vector2d>& truth) {
  CameraObservations& obs = cameras_[camera];
  obs.detections.push_back({stamp, pixel, reference, truth});
  const cameras::CalibrationPair pair{{reference.x(), reference.y(), params_.marker_height}, pixel};
  if (obs.collector.offer(pair) && obs.collector.full()) obs.full_at = stamp;
}

void CalibrationCollector::finish() { pending_.clear(); }

const CameraObservations* CalibrationCollector::camera(const std::string& id) const {
  const auto it = index_.find(id);
  return it == index_.end() ? nullptr : &cameras_[it->second];
}

bool CalibrationCollector::all_full() const {
  for (const auto& c : cameras_)
    if (!c.collector.full()) return false;
  return !cameras_.empty();
}

}  // namespace scenarios
