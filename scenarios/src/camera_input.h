#pragma once
// What the cameras saw, to every localizer (private to the runner).

#include <Eigen/Core>
#include <deque>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "localizer_run.h"
#include "online_calibration.h"
#include "scenarios/camera_pipeline.h"
#include "scenarios/recorder.h"
#include "sim/logs/carmen_writer.h"
#include "world/measurements.h"

namespace scenarios {

// Detections of the last 2 s, for the snapshots.
class RecentDetections {
 public:
  void add(const world::Detection& detection, double stamp);
  // Those of the kSeconds before `stamp` (none once the cameras stopped seeing the robot).
  std::vector<world::Detection> list(double stamp);

 private:
  static constexpr double kSeconds = 2.0;
  void drop_before(double t);
  std::deque<world::Detection> recent_;
};

// What the cameras saw, to every localizer: a marker found (through the
// camera's model, a floor detection) or a frame without it (negative
// evidence), from a rendered frame, an analytic camera or a log's line.
// Also recorded: events.csv, the snapshots' recent detections and which
// cameras saw nothing last, and the recorded log's camera line.
// `cameras`, `log` and `online` may be null.
class CameraInput {
 public:
  CameraInput(CameraPipeline* cameras, std::vector<LocalizerRun>& localizers, RunRecorder& recorder,
              sim::CarmenLogWriter* log, OnlineCalibration* online);

  // Camera `camera` processed a frame captured at `capture`; it arrived at
  // `stamp` (`rel` seconds from the start).
  void on_frame(const std::string& camera, double capture, const std::optional<cameras::MarkerDetection>& marker,
                double stamp, double rel);
  // The empty frames held back to be weighed together: before any other
  // measurement, and at the end. false: nothing was waiting.
  bool flush();
  // A floor detection with no camera model to go through (a source without cameras).
  void on_detection(const world::Detection& detection, double stamp, double rel);
  std::vector<world::Detection> recent(double stamp) { return recent_.list(stamp); }
  const std::set<std::string>& empty_cameras() const { return empty_; }

 private:
  void calibrate_online(const std::string& camera, double capture, const Eigen::Vector2d& pixel, double stamp);
  // What a camera's detector saw, as a log's camera line.
  void record_line(const std::string& camera, double at, const std::optional<cameras::MarkerDetection>& marker);

  CameraPipeline* cameras_;
  std::vector<LocalizerRun>& locs_;
  RunRecorder& rec_;
  sim::CarmenLogWriter* log_;
  OnlineCalibration* online_;
  std::size_t calibrating_localizer_ = 0;
  std::vector<const localization::VisibilityRaster*> empty_rasters_;
  double empty_stamp_ = 0.0;
  RecentDetections recent_;
  std::set<std::string> empty_;  // cameras whose latest frame showed no robot
};

}  // namespace scenarios
