#pragma once
// The stream's side of self-calibration's pair collection (the pairing
// itself is cameras::CalibrationCollector): where the robot was at each
// pixel's stamp, from the pose source
//   truth:    the reference pose (GroundTruth), interpolated between the two
//             reference poses around the stamp (a log's come at laser rate;
//             the last 5 s are kept, for a late camera's pixels);
//   estimate: the robot's own localizer, tracking from a known start, its
//             estimate moved back to the stamp by the odometry since
//             (estimate_at.h); a pixel seen while that estimate's position
//             spread is above max_position_sd_m is not used.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cameras/calibration_collection.h"
#include "cameras/calibration_collector.h"
#include "localization/mcl.h"
#include "scenarios/confidence.h"
#include "scenarios/position_history.h"
#include "world/measurements.h"
#include "world/robot_description.h"

namespace scenarios {

struct CollectorParams {
  cameras::PoseSource pose_source = cameras::PoseSource::kTruth;
  cameras::PairCollectorParams pairs;
  double max_position_sd_m = kConfidentSpreadM;  // estimate: bound on position_spread (confidence.h), metres
  double marker_height = world::default_marker_height();  // metres: the plane the marker moves in
};

class CalibrationCollector : private cameras::RobotPositions {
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
  void on_pixel(const std::string& camera, double stamp, const Eigen::Vector2d& pixel) {
    pairs_.on_pixel(camera, stamp, pixel, *this);
  }
  // Pixels still waiting for the reference pose after them: interpolation
  // needs the next one, so call at the end of the stream.
  void finish() { pairs_.finish(); }

  const cameras::CameraObservations* camera(const std::string& id) const { return pairs_.camera(id); }
  const std::vector<cameras::CameraObservations>& cameras() const { return pairs_.cameras(); }
  bool all_full() const { return pairs_.all_full(); }
  const localization::Mcl* localizer() const { return localizer_.get(); }

 private:
  At at(double stamp) const override;

  CollectorParams params_;
  std::unique_ptr<localization::Mcl> localizer_;
  PositionHistory truth_;  // the reference poses of the last 5 s
  cameras::CalibrationCollector pairs_;
};

}  // namespace scenarios
