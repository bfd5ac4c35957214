#pragma once
// Online self-calibration during a run (private to the runner; the paper's
// 3.2.2-3.2.3 done while the robot goes about its work): a camera with
// `calibration: online` starts unknown. Each marker it finds is paired with
// the robot's position from a localizer's own estimate, when that estimate is
// confident (position spread below max_position_sd_m), kept at the same
// spacing as `dsmcl calibrate` (0.2 m, up to 200 pairs). At 200 pairs the
// camera is calibrated as `dsmcl calibrate --pose-source estimate` would
// (calibrate_collection: Tsai, gross errors dropped, the detection model
// learned from every detection of the collection), and only from then on do
// its detections weigh the filters.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cameras/calibration_file.h"
#include "localization/estimate.h"
#include "scenarios/calibration_collector.h"
#include "scenarios/confidence.h"
#include "scenarios/scenario.h"

namespace scenarios {

struct OnlineCalibrationParams {
  cameras::PairCollectorParams pairs;  // 0.2 m, 200
  double max_position_sd_m = kConfidentSpreadM;  // metres: the estimate pose source's bound (confidence.h)
};

class OnlineCalibration {
 public:
  // The scenario's cameras with `calibration: online` (none: nothing to do).
  OnlineCalibration(const Scenario& scenario, const OnlineCalibrationParams& params = {});

  bool empty() const { return cameras_.empty(); }
  // Whether `camera` calibrates online and has not finished.
  bool collecting(const std::string& camera) const;

  struct Outcome {
    std::optional<cameras::CameraCalibration> calibration;  // nothing when it failed
    std::string message;                                    // for events.csv
  };
  // The marker `camera` found at `pixel`, with the robot's estimate at the
  // frame's stamp. Returns the outcome when this pair completed the
  // camera's collection (once per camera).
  std::optional<Outcome> on_marker(const std::string& camera, double stamp, const Eigen::Vector2d& pixel,
                                   const localization::Estimate& estimate);

  // Every camera calibrated so far, as a calibration file (the run folder's calibration.yaml).
  const cameras::CalibrationFile& calibrated() const { return calibrated_; }

 private:
  struct Camera {
    CameraObservations observations;
    std::pair<int, int> image_size;
    cameras::PinholeCamera truth;  // for the report's floor_rms_m only
    bool done = false;
  };
  const Scenario& scenario_;
  OnlineCalibrationParams params_;
  std::map<std::string, Camera> cameras_;
  double marker_height_;  // metres: the scenario robot's marker plane
  cameras::CalibrationFile calibrated_;
};

}  // namespace scenarios
