#pragma once
// Self-calibration of a scenario's cameras (issue 12; the paper's 3.2.2 and
// 3.2.3), as `dsmcl calibrate` runs it:
//   1. collect: the robot drives the generated calibration route
//      (sim::CalibrationDrive) through each named camera's view; the camera
//      pipeline finds the marker in the rendered frames; the collector pairs
//      each pixel with the robot's position from the pose source, 200 pairs
//      0.2 m apart per camera, and then the drive moves on. From a log, its
//      CAMDET lines (camera observations in its stream) take the place of the frames.
//   2. calibrate: cameras::calibrate_collection (calibration_collection.h).
// Only the simulator knows the true cameras: they are used for floor_rms_m
// (and nothing else) where given.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cameras/calibration.h"
#include "cameras/calibration_collection.h"
#include "cameras/calibration_file.h"
#include "scenarios/calibration_collector.h"
#include "scenarios/scenario.h"
#include "sim/logs/carmen_writer.h"
#include "sim/source.h"
#include "world/robot_description.h"

namespace scenarios {

// How to calibrate (method, robust threshold, ...: the base) and how to collect.
struct SelfCalibrationOptions : cameras::CollectionCalibrationOptions {
  CollectorParams collector;
  double max_duration_s = 1800.0;     // simulated seconds before the drive gives up
  double speed = 0.3;                 // m/s, the drive's cruise speed (the paper's)
  bool progress = false;              // a progress line on stderr
};

// Runs the scenario's world and cameras with the calibration drive in place
// of its controller, through `camera_ids` (all the scenario's cameras when
// empty; an unknown id is world::InputError). For the estimate pose source
// the scenario's first localizer tracks from the robot's start.
// With `record`, the drive's stream is also written as a CARMEN log (its
// odometry, scans, reference poses, and a CAMDET or CAMNODET line per frame),
// which collect_from_log turns into the same collection.
cameras::Collection collect_from_simulation(const Scenario& scenario, const std::vector<std::string>& camera_ids,
                                            const SelfCalibrationOptions& options,
                                            sim::CarmenLogWriter* record = nullptr);

// The same from a log: its measurement stream (reference poses, or odometry
// and scans for the estimate pose source, and the camera observations of its
// CAMDET lines). Every camera named in `image_sizes` is collected; other
// cameras' observations are ignored. `localizer`: estimate only.
cameras::Collection collect_from_log(sim::MeasurementSource& source,
                                     const std::map<std::string, std::pair<int, int>>& image_sizes,
                                     const SelfCalibrationOptions& options,
                                     std::unique_ptr<localization::Mcl> localizer);

// The localizer config the estimate pose source tracks with: `config`
// without random-sample recovery (a known start, no kidnapping).
localization::MclConfig calibration_tracking_config(localization::MclConfig config);

}  // namespace scenarios
