#include "camera_input.h"

#include <algorithm>
#include <limits>

#include "scenarios/confidence.h"
#include "scenarios/estimate_at.h"

namespace scenarios {

void RecentDetections::add(const world::Detection& d, double stamp) {
  recent_.push_back(d);
  drop_before(stamp - kSeconds);
}

std::vector<world::Detection> RecentDetections::list(double stamp) {
  drop_before(stamp - kSeconds);
  return {recent_.begin(), recent_.end()};
}

void RecentDetections::drop_before(double t) {
  while (!recent_.empty() && recent_.front().stamp < t) recent_.pop_front();
}

CameraInput::CameraInput(cameras::CameraPipeline* cameras, std::vector<LocalizerRun>& locs, RunRecorder& rec,
                         cameras::OnlineCalibration* online, const RunWindow& window, sim::StageClock& clock,
                         double& localizers_s, TeamInput* team)
    : cameras_(cameras), locs_(locs), rec_(rec), online_(online), team_(team), window_(window), clock_(clock),
      localizers_s_(localizers_s) {
  // Online calibration pairs come from the first localizer that weighs
  // camera detections (the one the cameras are for), else the first.
  for (std::size_t i = 0; i < locs.size(); ++i)
    if (locs[i].weighs_detections()) {
      calibrating_localizer_ = i;
      break;
    }
}

void CameraInput::consume(const world::Measurement& m) {
  if (const auto* o = std::get_if<world::MarkerObservation>(&m)) {
    on_observation(*o);
    clock_.lap(localizers_s_);
    return;
  }
  if (std::holds_alternative<world::CameraFrame>(m)) return;  // what its detector found follows it
  if (const auto* od = std::get_if<world::OdometryReading>(&m); od && team_) team_->on_odometry(*od);
  // Laps only after work (a clock read is 20 ns, and a simulation sends
  // some 200 measurements a second).
  if (flush()) clock_.lap(localizers_s_);
  if (const auto* ev = std::get_if<world::Event>(&m); ev && cameras_) cameras_->on_event(*ev);
}

void CameraInput::on_observation(const world::MarkerObservation& o) {
  if (!cameras_) return;
  const std::string& camera = o.camera_id;
  const double capture = o.stamp, stamp = o.stamp;
  const std::optional<cameras::MarkerDetection>& marker = o.marker;
  if (cameras_->mounted_on(camera)) {  // a robot saw (or did not see) another
    if (!marker || !team_) return;
    flush();
    if (const auto s = cameras_->to_sighting(o)) team_->on_sighting(*s, stamp);
    return;
  }
  // Online calibration pairs the first robot's marker with its estimate.
  if (marker && online_ && online_->collecting(camera)) {
    if (o.robot == 0) calibrate_online(camera, capture, marker->centre, stamp);
    return;  // an unknown camera: its frames are no evidence yet
  }
  if (o.robot == 0) {
    if (marker) empty_.erase(camera);
    else empty_.insert(camera);
  }
  if (marker) {
    flush();
    if (auto d = cameras_->to_detection(camera, *marker, capture)) {
      d->robot = o.robot;
      on_detection(*d, stamp, window_.rel(stamp));
    }
  } else if (const auto* raster = cameras_->raster(camera)) {
    // Frames of several cameras captured at one stamp, for one robot: one pass (flush).
    if (!empty_rasters_.empty() && (empty_stamp_ != capture || empty_robot_ != o.robot)) flush();
    empty_rasters_.push_back(raster);
    empty_stamp_ = capture;
    empty_robot_ = o.robot;
  }
}

bool CameraInput::flush() {
  if (empty_rasters_.empty()) return false;
  for (auto& l : locs_)
    if (l.robot() == empty_robot_) l.on_empty_frames(empty_rasters_, empty_stamp_);
  empty_rasters_.clear();
  return true;
}

void CameraInput::on_detection(const world::Detection& d, double stamp, double rel) {
  rec_.add_detection(d, stamp);
  recent_.add(d, stamp);
  const bool learned = cameras_ && cameras_->learned_model(d.camera_id);
  for (auto& l : locs_)
    if (l.robot() == d.robot) l.on_detection(d, learned, rel);
}

void CameraInput::calibrate_online(const std::string& camera, double capture, const Eigen::Vector2d& pixel,
                                   double stamp) {
  if (locs_.empty()) return;
  // At the capture stamp; older than the filter's odometry: no clusters, so unconfident.
  const localization::Mcl& filter = locs_[calibrating_localizer_].filter();
  const localization::Estimate then = estimate_at(filter, capture).value_or(localization::Estimate{});
  std::optional<Eigen::Vector2d> position;
  if (!then.clusters.empty() && confident(then)) position = then.pose.translation();
  const auto outcome = online_->on_marker(camera, capture, pixel, position);
  if (!outcome) return;
  if (outcome->calibration) cameras_->set_calibration(camera, *outcome->calibration);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  rec_.add_event({stamp, outcome->calibration ? "calibrated" : "calibration_failed", camera, nan, nan, outcome->message});
}

}  // namespace scenarios
