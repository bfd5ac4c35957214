#pragma once
// Belief snapshots: a bird's-eye PNG of one localizer at one time: the map,
// the particles shaded by weight, the true pose, the estimate with its 2-sigma
// covariance ellipse, the laser scan drawn from the estimate, both paths so
// far, cameras' fields of view and detection Gaussians, a legend and a scale bar.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "world/geometry.h"
#include "world/measurements.h"
#include "world/occupancy_grid.h"

namespace scenarios {

struct CameraView {
  std::string id;
  std::vector<Eigen::Vector2d> floor_polygon;  // visible floor, world frame
  bool on = true;
  // Its latest frame showed no robot and this localizer weighed that
  // (a negative detection): shaded darker.
  bool negative = false;
};

struct SnapshotInput {
  double t = 0.0;
  std::string title;  // e.g. "office_global / lf_5000"
  const world::OccupancyGrid* map = nullptr;
  const world::WorldGeometry* geometry = nullptr;  // optional, for furniture colours
  std::vector<Eigen::Vector2d> particles;
  std::vector<double> weights;  // same length, normalised
  bool has_truth = true;  // false on a log without reference poses: no true pose, path or error drawn
  world::Pose2 truth, estimate;
  Eigen::Matrix2d estimate_covariance = Eigen::Matrix2d::Zero();
  const world::LaserScan* scan = nullptr;  // drawn from the estimate
  std::vector<Eigen::Vector2d> true_path, estimated_path;
  std::vector<CameraView> cameras;
  std::vector<world::Detection> detections;  // recent ones, drawn as 2-sigma ellipses (the covariance the filter used)
};

cv::Mat draw_snapshot(const SnapshotInput& input, double pixels_per_metre);

}  // namespace scenarios
