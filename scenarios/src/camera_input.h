#pragma once
// What the cameras saw, to every localizer (private to the runner).

#include <Eigen/Core>
#include <deque>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "localizer_run.h"
#include "team_input.h"
#include "run_window.h"
#include "cameras/camera_pipeline.h"
#include "cameras/online_calibration.h"
#include "scenarios/recorder.h"
#include "sim/stream_loop.h"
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

// What the cameras saw, to every localizer: each camera observation in the
// stream (a marker found: through the camera's model, a floor detection; or
// a frame without it: negative evidence), whether it came from a rendered
// frame's detector, an analytic camera or a log's line. Also recorded:
// events.csv, the snapshots' recent detections and which cameras saw
// nothing last. Empty frames of one capture stamp are weighed together,
// before the next measurement of any other kind. `cameras` and `online`
// may be null.
class CameraInput : public sim::StreamConsumer {
 public:
  // `team` (may be null) takes the robot-mounted cameras' sightings.
  CameraInput(cameras::CameraPipeline* cameras, std::vector<LocalizerRun>& localizers, RunRecorder& recorder,
              cameras::OnlineCalibration* online, const RunWindow& window, sim::StageClock& clock,
              double& localizers_s, TeamInput* team = nullptr);

  void consume(const world::Measurement& m) override;
  // The empty frames held back to be weighed together (consume does it
  // before any other measurement; the run, at the end). false: nothing was waiting.
  bool flush();
  std::vector<world::Detection> recent(double stamp) { return recent_.list(stamp); }
  const std::set<std::string>& empty_cameras() const { return empty_; }

 private:
  void on_observation(const world::MarkerObservation& observation);
  void on_detection(const world::Detection& detection, double stamp, double rel);
  void calibrate_online(const std::string& camera, double capture, const Eigen::Vector2d& pixel, double stamp);

  cameras::CameraPipeline* cameras_;
  std::vector<LocalizerRun>& locs_;
  RunRecorder& rec_;
  cameras::OnlineCalibration* online_;
  TeamInput* team_;
  const RunWindow& window_;
  sim::StageClock& clock_;
  double& localizers_s_;
  std::size_t calibrating_localizer_ = 0;
  std::vector<const world::VisibilityRaster*> empty_rasters_;
  double empty_stamp_ = 0.0;
  std::size_t empty_robot_ = 0;  // whose marker the held-back frames did not show
  RecentDetections recent_;
  std::set<std::string> empty_;  // cameras whose latest frame did not show the first robot
};

}  // namespace scenarios
