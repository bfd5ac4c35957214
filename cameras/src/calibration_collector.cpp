#include "cameras/calibration_collector.h"

#include <utility>

namespace cameras {

CalibrationCollector::CalibrationCollector(const std::vector<std::string>& cameras,
                                           const CalibrationCollectorParams& params)
    : params_(params) {
  for (const auto& id : cameras) {
    index_[id] = cameras_.size();
    cameras_.push_back({id, PairCollector(params_.pairs), {}, 0, 0, std::nullopt});
  }
}

bool CalibrationCollector::pair(std::size_t camera, double stamp, const Eigen::Vector2d& pixel,
                                const RobotPositions& positions) {
  const RobotPositions::At at = positions.at(stamp);
  switch (at.kind) {
    case RobotPositions::At::Kind::kNotYet:
      return false;
    case RobotPositions::At::Kind::kUnsure:
      ++cameras_[camera].unconfident;
      return true;
    case RobotPositions::At::Kind::kUnknown:
      return true;
    case RobotPositions::At::Kind::kKnown:
      cameras_[camera].add({stamp, pixel, at.position, at.truth}, params_.marker_height);
      return true;
  }
  return true;
}

void CalibrationCollector::on_pixel(const std::string& camera, double stamp, const Eigen::Vector2d& pixel,
                                    const RobotPositions& positions) {
  const auto it = index_.find(camera);
  if (it == index_.end()) return;
  ++cameras_[it->second].seen;
  if (!pair(it->second, stamp, pixel, positions)) waiting_.push_back({it->second, stamp, pixel});
}

void CalibrationCollector::retry(const RobotPositions& positions) {
  if (waiting_.empty()) return;
  std::vector<Waiting> still;
  for (const Waiting& w : waiting_)
    if (!pair(w.camera, w.stamp, w.pixel, positions)) still.push_back(w);
  waiting_ = std::move(still);
}

const CameraObservations* CalibrationCollector::camera(const std::string& id) const {
  const auto it = index_.find(id);
  return it == index_.end() ? nullptr : &cameras_[it->second];
}

bool CalibrationCollector::all_full() const {
  for (const auto& c : cameras_)
    if (!c.collector.full()) return false;
  return !cameras_.empty();
}

}  // namespace cameras
