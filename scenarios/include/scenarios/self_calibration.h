#pragma once
// Self-calibration of a scenario's cameras (issue 12; the paper's 3.2.2 and
// 3.2.3), as `dsmcl calibrate` runs it:
//   1. collect: the robot drives the generated calibration route
//      (sim::CalibrationDrive) through each named camera's view; the camera
//      pipeline finds the marker in the rendered frames; the collector pairs
//      each pixel with the robot's position from the pose source, 200 pairs
//      0.2 m apart per camera, and then the drive moves on. From a log, its
//      CAMDET lines (camera observations in its stream) take the place of the frames.
//   2. calibrate: Tsai's coplanar method (and OpenCV's calibrateCamera and a
//      plain homography side by side) on each camera's pairs, then the
//      detection model learned from every detection through the calibrated
//      camera (cameras/detection_model.h).
// Only the simulator knows the true cameras: they are used for floor_rms_m
// (and nothing else) where given.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cameras/calibration.h"
#include "cameras/calibration_file.h"
#include "scenarios/calibration_collector.h"
#include "scenarios/scenario.h"
#include "sim/logs/carmen_writer.h"
#include "sim/source.h"
#include "world/robot_description.h"

namespace scenarios {

struct SelfCalibrationOptions {
  CollectorParams collector;
  cameras::CalibrationMethod method = cameras::CalibrationMethod::kTsai;  // whose camera is written
  cameras::CalibrationOptions calibration;
  std::size_t model_block_size = 20;  // detections per held-out block (fit_detection_models)
  // Pairs further than this from the camera the others give are dropped
  // (cameras::calibrate_robust): a gross error of the pose source or the
  // detector, not pixel noise (the estimate's few centimetres are ~5 px).
  double outlier_threshold_px = 20.0;
  double max_duration_s = 1800.0;     // simulated seconds before the drive gives up
  double speed = 0.3;                 // m/s, the drive's cruise speed (the paper's)
  bool progress = false;              // a progress line on stderr
};

struct Collection {
  std::vector<CameraObservations> cameras;  // simulation: in the order asked for; log: by camera id
  std::map<std::string, std::pair<int, int>> image_sizes;  // camera -> (width, height), pixels
  std::vector<std::string> notes;  // what a user should know (a leg skipped, the drive ran out of time)
  double marker_height = world::default_marker_height();  // metres: the plane of every pair
  double sim_seconds = 0.0;
  double wall_seconds = 0.0;
};

// Runs the scenario's world and cameras with the calibration drive in place
// of its controller, through `camera_ids` (all the scenario's cameras when
// empty; an unknown id is world::InputError). For the estimate pose source
// the scenario's first localizer tracks from the robot's start.
// With `record`, the drive's stream is also written as a CARMEN log (its
// odometry, scans, reference poses, and a CAMDET or CAMNODET line per frame),
// which collect_from_log turns into the same collection.
Collection collect_from_simulation(const Scenario& scenario, const std::vector<std::string>& camera_ids,
                                   const SelfCalibrationOptions& options, sim::CarmenLogWriter* record = nullptr);

// The same from a log: its measurement stream (reference poses, or odometry
// and scans for the estimate pose source, and the camera observations of its
// CAMDET lines). Every camera named in `image_sizes` is collected; other
// cameras' observations are ignored. `localizer`: estimate only.
Collection collect_from_log(sim::MeasurementSource& source, const std::map<std::string, std::pair<int, int>>& image_sizes,
                            const SelfCalibrationOptions& options, std::unique_ptr<localization::Mcl> localizer);

// The localizer config the estimate pose source tracks with: `config`
// without random-sample recovery (a known start, no kidnapping).
localization::MclConfig calibration_tracking_config(localization::MclConfig config);

// Calibrates every camera of `collection`. `true_cameras` (by id; may be
// empty) and `world` give floor_rms_m. Degenerate input (a camera that never
// saw the robot, too few pairs, pairs on a line) is world::InputError at
// `source`, key `cameras.<id>`.
cameras::CalibrationFile calibrate_collection(const Collection& collection,
                                              const std::map<std::string, cameras::PinholeCamera>& true_cameras,
                                              const world::WorldGeometry* world, const SelfCalibrationOptions& options,
                                              const std::string& source);

}  // namespace scenarios
