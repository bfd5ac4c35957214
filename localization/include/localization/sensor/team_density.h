#pragma once
// Where one robot of a team is, from another robot's belief and what one of
// them saw of the other (the paper's eq. 8 for a detector whose own belief is
// uncertain; Fox, Burgard, Kruppa and Thrun, "A probabilistic approach to
// collaborative multi-robot localization", Autonomous Robots 8(3), 2000):
//   Bel(l) <- Bel(l) * integral P(l | l', r) Bel'(l') dl'.
// The integral is a mixture of 2-D Gaussians, one per leaf of a density tree
// (Fox et al.'s) over the other robot's particles pushed through the
// observation: the leaf with the most weighted spread is split at its
// weighted median until there are max_components leaves or each is narrower
// than the observation's Gaussian; each leaf's Gaussian is its points'
// weighted mean and scatter plus the observation's covariance turned by the
// detector's heading. Weighing N particles then costs N x leaves Gaussians
// (2,000 x 96 with the tree built: 0.8 ms), not N x M kernel sums.
// A share eps of observations are wrong (another robot taken for this one, a
// marker half hidden): p = (1 - eps) mixture + eps / free area, so that one
// wrong observation cannot wipe out the true hypothesis.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "localization/particles.h"
#include "world/pose2.h"

namespace localization {

// What robot i's camera says of robot j: j's marker in i's frame.
struct RelativeObservation {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();        // metres; x forward, y left
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  // m^2, in i's frame, symmetric positive definite
};

struct TeamDensityParams {
  std::size_t max_components = 96;  // leaves of the density tree, at most (4% of the kernel sum; 48: 16%)
  double outlier_weight = 0.05;     // eps in [0, 1): as the fixed cameras' (DetectionModelParams)
  int heading_bins = 32;            // the detector's side: the observation's covariance turned per bin
};

class TeamDensity {
 public:
  // Where the detected robot j is: detector i's particles (each moved by
  // `detector_motion`, its odometry from its last update to the stamp)
  // composed with the observation. Weigh j's particles at their positions.
  // `outlier_density`: 1 / free area of the map (1/m^2).
  // Throws std::invalid_argument for an empty set, a covariance that is not
  // symmetric positive definite or parameters out of range.
  static TeamDensity of_detected(const ParticleSet& detector, const world::Pose2& detector_motion,
                                 const RelativeObservation& observation, double outlier_density,
                                 const TeamDensityParams& params = {});
  // Where the detector i is: the detected robot's particles (moved by
  // `detected_motion`), against each of i's poses composed with the
  // observation. Weigh i's particles by pose (the heading matters).
  static TeamDensity of_detector(const ParticleSet& detected, const world::Pose2& detected_motion,
                                 const RelativeObservation& observation, double outlier_density,
                                 const TeamDensityParams& params = {});

  // log p(observation | the weighed robot at pose (x, y, theta)), 1/m^2;
  // cos_t and sin_t are theta's.
  double log_at(double x, double y, double cos_t, double sin_t) const;
  // log(eps * outlier density): what a pose the mixture does not reach gets.
  double log_outlier() const { return log_outlier_; }
  std::size_t components() const { return means_.size(); }
  // The mixture's weighted mean (metres): where the other robot's belief
  // puts this one (the detected side), or the other robot (the detector's side).
  Eigen::Vector2d mean() const;

 private:
  TeamDensity() = default;
  // Splits the points into leaves and fills the mixture; `turned` (per
  // point) is the observation's covariance turned by its heading, or empty.
  void build(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& weights,
             const std::vector<Eigen::Vector3d>& turned, const RelativeObservation& observation, bool detector_side,
             double outlier_density, const TeamDensityParams& params);

  bool detector_side_ = false;
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero();  // the observation: the detector's side adds it, turned
  int heading_bins_ = 1;
  std::vector<Eigen::Vector2d> means_;
  std::vector<double> weights_;
  std::vector<double> mean_x_, mean_y_;  // the means again, for the weighing loop (x ascending)
  static constexpr double kReachSigmas = 7.0;
  double reach_x_ = 0.0;  // metres: kReachSigmas standard deviations in x of the widest component
  // Per heading bin and component ([bin * components + k]):
  // log(weight (1 - eps) / (2 pi sqrt(det C))) and -1/2 C^-1 (xy doubled).
  std::vector<double> log_norm_, info_xx_, info_xy_, info_yy_;
  double log_outlier_ = 0.0;
  double log_keep_ = 0.0;            // log(1 - eps)
};

}  // namespace localization
