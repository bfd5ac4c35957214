#pragma once
// The calibration drive: the robot visits the cameras a user names, one leg
// per camera, and on each sweeps the camera's view of the marker plane with
// a generated zig-zag (coverage_zigzag), joined to wherever the robot is by
// plan_path. Whoever collects the camera's pairs ends a leg early with
// finish_camera (at 200 pairs, say); the drive then goes on to the next camera.

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cameras/camera_config.h"
#include "sim/config.h"
#include "sim/controllers.h"
#include "sim/coverage_route.h"
#include "world/distance_field.h"
#include "world/occupancy_grid.h"

namespace sim {

struct CameraRoute {
  std::string camera_id;
  std::vector<Eigen::Vector2d> waypoints;  // world frame, metres: the sweep of the camera's view
};

// The view of `camera` on the plane z = marker_height (metres) in `world`,
// swept by coverage_zigzag on `map`/`field`.
CameraRoute camera_route(const cameras::CameraConfig& camera, const world::WorldGeometry& world, double marker_height,
                         const world::OccupancyGrid& map, const world::DistanceField& field,
                         const CoverageParams& params = {});

struct SkippedCamera {
  std::string camera_id;
  std::string reason;
};

class CalibrationDrive : public Controller {
 public:
  // `driving`: speed, heading_gain and waypoint_tolerance of the waypoint
  // controller that follows each leg (other fields ignored). `clearance`
  // (metres, see planning_clearance) is what the approach paths keep from
  // walls. Legs run in the order of `routes`.
  CalibrationDrive(const world::OccupancyGrid& map, const RobotConfig& robot, const ControllerConfig& driving,
                   std::vector<CameraRoute> routes, double clearance);

  // The robot comes to rest at each corner sharper than 45 degrees (a sweep
  // line's end) and at the end of each leg before it turns: driving on at
  // speed would carry it ~0.1 m past the corner, toward the wall the line
  // ends at. Each approach is planned from the true pose once at rest.
  WheelSpeeds command(double time_s, const world::Pose2& pose) override;
  bool done() const override { return leg_ >= routes_.size(); }

  // Ends that camera's leg: at once when it is the current one (the robot
  // stops, then plans to the next leg's start), or when it comes up. Unknown
  // ids are ignored.
  void finish_camera(const std::string& camera_id);
  // The camera whose leg is running (approach included), nothing when done.
  std::optional<std::string> current_camera() const;
  // Legs that could not be driven (empty route, start unreachable), in order.
  const std::vector<SkippedCamera>& skipped() const { return skipped_; }

 private:
  void start_leg(const world::Pose2& pose);  // leg_'s follower, or leg_ skipped (and counted on)

  world::OccupancyGrid map_;
  world::DistanceField field_;
  RobotConfig robot_;
  ControllerConfig driving_;
  std::vector<CameraRoute> routes_;
  std::vector<bool> finished_;  // per route: finish_camera was called
  double clearance_;
  std::size_t leg_ = 0;
  std::vector<std::vector<Eigen::Vector2d>> stretches_;  // the current leg, split at its sharp corners
  std::size_t stretch_ = 0;
  bool rest_ = false;                             // stand still before going on (a corner, a leg's end)
  double resume_at_s_ = -INFINITY;                // standing still until then
  std::unique_ptr<WaypointController> follower_;  // drives stretches_[stretch_]; null until the leg starts
  std::vector<SkippedCamera> skipped_;
};

}  // namespace sim
