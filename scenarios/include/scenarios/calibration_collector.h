#pragma once
// What the cameras saw while the robot's position was known, for
// self-calibration (the paper's 3.2.2-3.2.3). Fed a time-ordered stream
// (simulator or log) and the marker pixels the cameras found, it pairs each
// pixel with where the robot was at the pixel's stamp:
//   truth:    the reference pose (GroundTruth), interpolated between the two
//             reference poses around the stamp (a log's come at laser rate;
//             the last 5 s are kept, for a late camera's pixels);
//   estimate: the robot's own localizer, tracking from a known start, its
//             estimate moved back to the stamp by the odometry since
//             (estimate_at.h); a pixel seen while that estimate's position
//             spread is above max_position_sd_m is not used (the reviewer's
//             question: how much error does the robot's own estimate cause?).
// Each camera keeps its pairs with cameras::PairCollector, and every
// detection for the detection model.

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cameras/pair_collector.h"
#include "localization/mcl.h"
#include "scenarios/confidence.h"
#include "scenarios/position_history.h"
#include "world/measurements.h"
#include "world/robot_description.h"

namespace scenarios {

enum class PoseSource { kTruth, kEstimate };
std::string pose_source_name(PoseSource source);
std::optional<PoseSource> parse_pose_source(const std::string& name);

struct CollectorParams {
  PoseSource pose_source = PoseSource::kTruth;
  cameras::PairCollectorParams pairs;
  double max_position_sd_m = kConfidentSpreadM;  // estimate: bound on position_spread (confidence.h), metres
  double marker_height = world::default_marker_height();  // metres: the plane the marker moves in
};

// One marker detection with the robot's position at its stamp.
struct ObservedDetection {
  double stamp = 0.0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  Eigen::Vector2d reference = Eigen::Vector2d::Zero();  // from the pose source, metres
  std::optional<Eigen::Vector2d> truth;                 // the reference pose, where the stream has one
};

struct CameraObservations {
  std::string camera;
  cameras::PairCollector collector;
  std::vector<ObservedDetection> detections;  // every one with a trusted position, in time order
  std::size_t seen = 0;          // pixels offered (trusted or not)
  std::size_t unconfident = 0;   // estimate: dropped while the localizer was unsure
  std::optional<double> full_at; // stamp when the collector reached its target
};

class CalibrationCollector {
 public:
  // `cameras`: the ids to collect for (pixels of other cameras are ignored).
  // `localizer` is required for the estimate pose source (it is fed the
  // stream's odometry and scans) and ignored for truth.
  CalibrationCollector(const std::vector<std::string>& cameras, const CollectorParams& params,
                       std::unique_ptr<localization::Mcl> localizer);

  // Odometry, scans and reference poses; other measurements are ignored.
  void on_measurement(const world::Measurement& m);
  // The marker seen at `pixel` by `camera` in a frame captured at `stamp`
  // (before the last measurement's stamp for a camera with latency).
  void on_pixel(const std::string& camera, double stamp, const Eigen::Vector2d& pixel);
  // Pixels still waiting for the reference pose after them: interpolation
  // needs the next one, so call at the end of the stream.
  void finish();

  const CameraObservations* camera(const std::string& id) const;
  const std::vector<CameraObservations>& cameras() const { return cameras_; }
  bool all_full() const;
  const localization::Mcl* localizer() const { return localizer_.get(); }

 private:
  struct Pending {
    std::size_t camera;
    double stamp;
    Eigen::Vector2d pixel;
  };
  void use(std::size_t camera, double stamp, const Eigen::Vector2d& pixel, const Eigen::Vector2d& reference,
           const std::optional<Eigen::Vector2d>& truth);
  std::optional<Eigen::Vector2d> truth_at(double stamp) const;

  CollectorParams params_;
  std::unique_ptr<localization::Mcl> localizer_;
  std::vector<CameraObservations> cameras_;
  std::map<std::string, std::size_t> index_;
  PositionHistory truth_;         // the reference poses of the last 5 s
  std::vector<Pending> pending_;  // truth source: pixels after the latest reference pose
};

}  // namespace scenarios
