#include "sim/calibration_drive.h"

#include <cassert>
#include <cmath>
#include <sstream>

#include "sim/path_planner.h"

namespace sim {
namespace {

// `targets` cut after every waypoint where the path turns by more than
// `max_turn` radians (the robot comes from `start`).
std::vector<std::vector<Eigen::Vector2d>> split_at_corners(const Eigen::Vector2d& start,
                                                           const std::vector<Eigen::Vector2d>& targets,
                                                           double max_turn) {
  std::vector<std::vector<Eigen::Vector2d>> stretches(1);
  Eigen::Vector2d previous = start;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    stretches.back().push_back(targets[i]);
    if (i + 1 == targets.size()) break;
    const Eigen::Vector2d in = targets[i] - previous, out = targets[i + 1] - targets[i];
    const double turn = std::atan2(std::abs(in.x() * out.y() - in.y() * out.x()), in.dot(out));
    if (turn > max_turn) stretches.emplace_back();
    previous = targets[i];
  }
  return stretches;
}

}  // namespace

CameraRoute camera_route(const cameras::CameraConfig& camera, const world::WorldGeometry& world, double marker_height,
                         const world::OccupancyGrid& map, const world::DistanceField& field,
                         const CoverageParams& params) {
  cameras::VisibleFloorParams view;
  view.plane_height = marker_height;
  view.resolution = map.resolution();
  const cameras::FloorRegion region = cameras::visible_floor_region(camera.camera(), world, view);
  return {camera.id, coverage_zigzag(region, map, field, params).waypoints};
}

CalibrationDrive::CalibrationDrive(const world::OccupancyGrid& map, const RobotConfig& robot,
                                   const ControllerConfig& driving, std::vector<CameraRoute> routes, double clearance)
    : map_(map),
      // A little beyond the clearance: cells further away all count the same.
      field_(map, clearance + map.resolution()),
      robot_(robot),
      driving_(driving),
      routes_(std::move(routes)),
      finished_(routes_.size(), false),
      clearance_(clearance) {
  assert(clearance > 0.0);
  driving_.loop = false;
}

void CalibrationDrive::start_leg(const world::Pose2& pose) {
  const CameraRoute& route = routes_[leg_];
  std::ostringstream reason;
  std::optional<std::vector<Eigen::Vector2d>> approach;
  if (route.waypoints.empty()) {
    reason << "no sweep lines: none of the view is ground the robot can reach";
  } else {
    approach = plan_path(map_, field_, pose.translation(), route.waypoints.front(), clearance_);
    if (!approach)
      reason << "no collision-free path from (" << pose.x << ", " << pose.y << ") to the sweep's start ("
             << route.waypoints.front().x() << ", " << route.waypoints.front().y() << ")";
  }
  if (!approach) {
    skipped_.push_back({route.camera_id, reason.str()});
    ++leg_;
    return;
  }
  // The approach ends at the sweep's first waypoint; the robot's own position is not a target.
  std::vector<Eigen::Vector2d> targets(approach->begin() + 1, approach->end());
  targets.insert(targets.end(), route.waypoints.begin() + 1, route.waypoints.end());
  stretches_ = split_at_corners(pose.translation(), targets, M_PI / 4);
  stretch_ = 0;
  follower_ = std::make_unique<WaypointController>(stretches_[0], driving_, robot_);
}

WheelSpeeds CalibrationDrive::command(double time_s, const world::Pose2& pose) {
  while (leg_ < routes_.size()) {
    if (finished_[leg_]) {
      follower_.reset();
      ++leg_;
      continue;
    }
    if (rest_) {
      // Long enough for the wheels to come to rest from cruise speed.
      resume_at_s_ = time_s + driving_.speed / robot_.max_wheel_acceleration;
      rest_ = false;
    }
    if (time_s < resume_at_s_) return {};
    if (!follower_) {
      start_leg(pose);
      continue;
    }
    const WheelSpeeds w = follower_->command(time_s, pose);
    if (!follower_->done()) return w;
    rest_ = true;
    if (++stretch_ < stretches_.size()) {
      follower_ = std::make_unique<WaypointController>(stretches_[stretch_], driving_, robot_);
      continue;
    }
    follower_.reset();
    ++leg_;
  }
  return {};
}

void CalibrationDrive::finish_camera(const std::string& camera_id) {
  for (std::size_t i = 0; i < routes_.size(); ++i)
    if (routes_[i].camera_id == camera_id) finished_[i] = true;
  // The current leg ends now, so current_camera() and done() tell at once.
  while (leg_ < routes_.size() && finished_[leg_]) {
    follower_.reset();
    ++leg_;
    rest_ = true;
  }
}

std::optional<std::string> CalibrationDrive::current_camera() const {
  if (done()) return std::nullopt;
  return routes_[leg_].camera_id;
}

}  // namespace sim
