#pragma once
// The joint detection model of a fixed camera (the paper's eq. 7/8): a camera
// that sees the robot gives a floor position with a covariance; the heading
// is uniform (a camera cannot see it). A share of detections are outliers (a
// false detection, a calibration poor in one corner of the view), modelled by
// a uniform density over the map's free area so that one bad detection
// cannot wipe out the true hypothesis:
//   p(detection | pose) = (1 - eps) N(pose_xy; position, covariance) + eps / free_area

#include <Eigen/Core>
#include <string>

#include "world/occupancy_grid.h"
#include "world/pose2.h"

namespace localization {

// What the filter gets from a camera that saw the robot (never an image or a
// camera model).
struct DetectionObservation {
  double stamp = 0.0;                                        // seconds, capture time
  std::string camera_id;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();        // metres, world frame
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  // m^2, symmetric positive definite
};

struct DetectionModelParams {
  // eps: share of detections that are outliers, in [0, 1). 0.05 is five
  // times the detector's upper bound on false detections (0 of 300 frames
  // without the robot, cameras/README.md: < 1% at 95%) to cover calibration
  // and timing errors too; localization/README.md "Camera detections".
  double outlier_weight = 0.05;
};

// One detection's log-likelihood as a function of the pose (log of the
// density above, 1/m^2). A small value: copy it into a std::function freely.
class DetectionLikelihood {
 public:
  DetectionLikelihood(const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance, double outlier_weight,
                      double outlier_density);

  double operator()(const world::Pose2& pose) const { return at(pose.x, pose.y); }
  double at(double x, double y) const;
  // log(eps * outlier density): the likelihood of a pose the Gaussian does not reach.
  double log_outlier() const { return log_outlier_; }
  Eigen::Vector2d mean() const { return {mean_x_, mean_y_}; }

 private:
  double mean_x_, mean_y_;
  double info_xx_, info_xy_, info_yy_;  // inverse covariance, 1/m^2
  double log_gaussian_peak_;            // log((1 - eps) / (2 pi sqrt(det covariance)))
  double log_outlier_;                  // log(eps * outlier density); -inf for eps 0
};

// Sensor resetting (Lenser and Veloso 2000) for a detection the belief cannot
// explain: the robot is where the camera saw it and no particle is there
// (global localization before the particles found it, a kidnapping). The
// filter then gives `share` of its weight, and as many of its lightest
// particles, to poses drawn from the detection's Gaussian with uniform
// headings, and lets the laser and the next detections weigh them. The
// belief explains the detection with probability
//   P(inlier | belief) = 1 - eps * outlier density / p(detection | belief);
// resetting starts below `below`. A tracking filter keeps it near 1 - eps, so
// it never resets; a single false detection draws `share` of the weight to a
// place the laser then refutes, while the rest of the belief keeps its shape.
struct DetectionResetting {
  double below = 0.5;  // in (0, 1]
  double share = 0.1;  // in (0, 1)
};

class DetectionModel {
 public:
  // The outlier density is 1 / (free cells x resolution^2) of `map`.
  // Throws std::invalid_argument for eps outside [0, 1) or a map without free cells.
  DetectionModel(const DetectionModelParams& params, const world::OccupancyGrid& map);

  // Throws std::invalid_argument for a covariance that is not symmetric
  // positive definite or a position that is not finite.
  DetectionLikelihood operator()(const DetectionObservation& detection) const;

  const DetectionModelParams& params() const { return params_; }
  double outlier_density() const { return outlier_density_; }  // 1/m^2

 private:
  DetectionModelParams params_;
  double outlier_density_;
};

}  // namespace localization
