#pragma once
// Belief snapshots: a bird's-eye PNG of one localizer at one time: the map,
// the particles shaded by weight, the true pose, the estimate with its 2-sigma
// covariance ellipse, the laser scan drawn from the estimate, both paths so
// far, cameras' fields of view and detection Gaussians, a legend and a scale bar.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "world/geometry.h"
#include "world/map_canvas.h"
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

// Another robot of the team in this localizer's picture: its localizer of
// the same name's particles, in its own colour (its marker's front colour),
// its true pose and its mounted cameras' fields of view.
struct TeammateLayer {
  std::string id;
  cv::Scalar color;  // BGR
  std::vector<Eigen::Vector2d> particles;
  std::optional<world::Pose2> truth;
  std::vector<std::vector<Eigen::Vector2d>> camera_wedges;  // world frame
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
  // A team's: the particles' colour (this robot's marker), its own mounted
  // cameras' fields of view, its teammates, and a line from detector to
  // detected (true positions) for each recent sighting between two robots.
  std::optional<cv::Scalar> particle_color;
  std::vector<std::vector<Eigen::Vector2d>> camera_wedges;
  std::vector<TeammateLayer> teammates;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> sightings;
};

cv::Mat draw_snapshot(const SnapshotInput& input, double pixels_per_metre);

// draw_snapshot's pictures, pixel for pixel, for the many snapshots of a
// run: the layers that do not change (the map and the furniture) are drawn
// once, and those the localizers' pictures of one moment share (the
// cameras' views and the true path, when equal) once per moment. They were
// half of a snapshot's drawing. The map and the geometry it drew must not
// change while it draws (a run's do not).
class SnapshotPainter {
 public:
  explicit SnapshotPainter(double pixels_per_metre) : ppm_(pixels_per_metre) {}
  cv::Mat draw(const SnapshotInput& input);

 private:
  // Each kept picture with what it was drawn from.
  struct StillLayers {  // the map and the furniture
    std::optional<world::MapCanvas> canvas;
    const world::OccupancyGrid* map = nullptr;
    const world::WorldGeometry* geometry = nullptr;
  };
  struct MomentLayers {  // the still layers with the cameras and the true path
    std::optional<world::MapCanvas> canvas;
    std::vector<CameraView> cameras;
    bool has_truth = false;
    std::vector<Eigen::Vector2d> true_path;
  };
  const world::MapCanvas& shared_layers(const SnapshotInput& input);
  double ppm_;
  StillLayers still_;
  MomentLayers moment_;
};

}  // namespace scenarios
