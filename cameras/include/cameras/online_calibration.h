#pragma once
// Online self-calibration during a run (the paper's 3.2.2-3.2.3 done while
// the robot goes about its work): a camera with `calibration: online`
// starts unknown. Each marker it finds is paired with the robot's position
// from a localizer's own estimate at the frame's stamp, when the caller
// trusts that estimate (scenarios: position spread at most
// kConfidentSpreadM), kept at the same spacing as `dsmcl calibrate` (0.2 m,
// up to 200 pairs). At 200 pairs the camera is calibrated as `dsmcl
// calibrate --pose-source estimate` would (calibrate_collection: Tsai, gross
// errors dropped, the detection model learned from every detection of the
// collection), and only from then on do its detections weigh the filters.

#include <Eigen/Core>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cameras/calibration_collection.h"
#include "cameras/calibration_file.h"
#include "cameras/camera_config.h"
#include "world/geometry.h"

namespace cameras {

struct OnlineCalibrationParams {
  PairCollectorParams pairs;  // 0.2 m, 200
};

class OnlineCalibration {
 public:
  // The cameras with `calibration: online` but those in `calibrated` (a
  // calibration file given wins); none: nothing to do. `world` (kept by
  // reference) gives the report's floor_rms_m against each camera's true
  // model; `marker_height` is the robot marker's plane; `source` names the
  // scenario file in the calibration file and its errors.
  OnlineCalibration(const std::vector<CameraConfig>& cameras, const std::set<std::string>& calibrated,
                    const world::WorldGeometry& world, double marker_height, const std::string& source,
                    const OnlineCalibrationParams& params = {});

  bool empty() const { return cameras_.empty(); }
  // Whether `camera` calibrates online and has not finished.
  bool collecting(const std::string& camera) const;

  struct Outcome {
    std::optional<CameraCalibration> calibration;  // nothing when it failed
    std::string message;                           // for events.csv
  };
  // The marker `camera` found at `pixel` in the frame captured at `stamp`,
  // with the robot's position then (nothing: the localizer was unsure).
  // Returns the outcome when this pair completed the camera's collection
  // (once per camera).
  std::optional<Outcome> on_marker(const std::string& camera, double stamp, const Eigen::Vector2d& pixel,
                                   const std::optional<Eigen::Vector2d>& position);

  // Every camera calibrated so far, as a calibration file (the run folder's calibration.yaml).
  const CalibrationFile& calibrated() const { return calibrated_; }

 private:
  struct Camera {
    CameraObservations observations;
    std::pair<int, int> image_size;
    PinholeCamera truth;  // for the report's floor_rms_m only
    bool done = false;
  };
  const world::WorldGeometry& world_;
  std::string source_;
  OnlineCalibrationParams params_;
  std::map<std::string, Camera> cameras_;
  double marker_height_;  // metres
  CalibrationFile calibrated_;
};

}  // namespace cameras
