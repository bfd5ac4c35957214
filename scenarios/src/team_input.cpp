#include "team_input.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <memory>

#include "localization/sensor/robot_detection.h"
#include "localization/sensor/team_density.h"
#include "scenarios/confidence.h"
#include "scenarios/estimate_at.h"

namespace scenarios {

TeamInput::TeamInput(const Scenario& sc, std::vector<LocalizerRun>& locs, RunRecorder& rec,
                     const cameras::CameraPipeline* cameras)
    : sc_(sc), locs_(locs), rec_(rec) {
  if (cameras)
    for (const cameras::CameraConfig& c : cameras->configs())
      if (const cameras::RelativeDetectionModel* m = cameras->relative_model(c.id)) {
        char detail[160];
        std::snprintf(detail, sizeof detail,
                      "range_sigma_m=%.4f range_sigma_per_m=%.4f bearing_sigma_rad=%.5f pairs=%zu", m->range_sigma_m,
                      m->range_sigma_per_m, m->bearing_sigma_rad, m->pairs);
        rec_.add_event({0.0, "relative_model", c.id, NAN, NAN, detail});
      }
  const world::OccupancyGrid& map = *sc.map;
  outlier_density_ = 1.0 / std::max(static_cast<double>(map.count(world::OccupancyGrid::kFree)) * map.resolution() *
                                        map.resolution(),
                                    1e-6);
  for (const LocalizerSpec& spec : sc.localizers)
    if (spec.robots.positive) gates_.emplace(spec.name, localization::TeamExchangeGate(spec.robots.gate));
}

LocalizerRun* TeamInput::run(std::size_t robot, const std::string& localizer) {
  for (LocalizerRun& l : locs_)
    if (l.robot() == robot && l.name() == localizer) return &l;
  return nullptr;
}

void TeamInput::on_odometry(const world::OdometryReading& o) {
  const std::string& id = sc_.robots.at(o.robot).id;
  for (auto& [name, gate] : gates_) gate.track(id, o.pose);
}

void TeamInput::on_sighting(const cameras::RobotSighting& s, double stamp) {
  const std::string& detector = sc_.robots.at(s.detector).id;
  const std::string& detected = sc_.robots.at(s.detected).id;
  char detail[160];
  std::snprintf(detail, sizeof detail, "detector=%s detected=%s range=%.3f bearing=%.4f u=%.2f v=%.2f",
                detector.c_str(), detected.c_str(), s.position.norm(), std::atan2(s.position.y(), s.position.x()),
                s.pixel.x(), s.pixel.y());
  // Where: the detector's true position is not the filter's to know; the
  // sighting in the detector's frame is in the detail.
  rec_.add_event({stamp, "robot_detection", s.camera_id, NAN, NAN, detail});
  recent_.push_back(s);
  while (!recent_.empty() && recent_.front().stamp < stamp - 2.0) recent_.erase(recent_.begin());

  const localization::RelativeObservation observation{s.position, s.covariance};
  for (const LocalizerSpec& spec : sc_.localizers) {
    if (!spec.robots.positive) continue;
    LocalizerRun* i = run(s.detector, spec.name);
    LocalizerRun* j = run(s.detected, spec.name);
    if (!i || !j || i->filter().size() == 0 || j->filter().size() == 0) continue;
    // Both densities from the beliefs as they are, before either changes.
    const auto motion_i = i->filter().motion_since_update(s.stamp);
    const auto motion_j = j->filter().motion_since_update(s.stamp);
    if (!motion_i || !motion_j) continue;  // older than the odometry kept
    const double below = spec.robots.informative_below_m;
    const bool i_knows = position_spread(i->filter().estimate()) < below;
    const bool j_knows = position_spread(j->filter().estimate()) < below;
    if (!i_knows && !j_knows) continue;  // nothing to tell: not an exchange
    if (!gates_.at(spec.name).admit(detector, detected)) continue;
    std::shared_ptr<const localization::TeamDensity> of_j, of_i;
    if (i_knows)
      of_j = std::make_shared<const localization::TeamDensity>(localization::TeamDensity::of_detected(
          i->filter().particles(), *motion_i, observation, outlier_density_, spec.robots.density));
    if (j_knows)
      of_i = std::make_shared<const localization::TeamDensity>(localization::TeamDensity::of_detector(
          j->filter().particles(), *motion_j, observation, outlier_density_, spec.robots.density));
    if (of_j) {
      // Where i's estimate and the sighting put j: what j resets from when
      // its belief cannot explain the sighting (it lost the true place).
      const localization::Estimate then = estimate_at(i->filter(), s.stamp).value_or(i->filter().estimate());
      const Eigen::Matrix2d turn = Eigen::Rotation2Dd(then.pose.theta).toRotationMatrix();
      const Eigen::Vector2d at = (then.pose * world::Pose2(s.position.x(), s.position.y(), 0.0)).translation();
      const Eigen::Matrix2d spread = turn * s.covariance * turn.transpose() + then.covariance.topLeftCorner<2, 2>();
      const localization::DetectionObservation from{s.stamp, s.camera_id, at, spread};
      j->on_robot_detection({s.stamp, of_j}, &from, spec.robots.resetting);
    }
    if (of_i) i->on_robot_detection({s.stamp, of_i}, nullptr, spec.robots.resetting);
  }
}

std::vector<cameras::RobotSighting> TeamInput::recent(double stamp) const {
  std::vector<cameras::RobotSighting> out;
  for (const auto& s : recent_)
    if (s.stamp >= stamp - 2.0) out.push_back(s);
  return out;
}

}  // namespace scenarios
