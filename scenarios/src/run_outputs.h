#pragma once
// When the run writes its pictures (private to the runner): belief snapshots
// at the scenario's and the run's times, and camera frames to frames/.

#include <map>
#include <string>
#include <vector>

#include "scenarios/recorder.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "world/measurements.h"

namespace scenarios {

// When to draw belief snapshots: the scenario's times, the run's, and every
// snapshot_interval, in seconds from the start.
class SnapshotSchedule {
 public:
  SnapshotSchedule(const Scenario& scenario, const RunOptions& options, double end_s);
  // True once for each scan at or after a due time (several due times: one snapshot).
  bool due(double rel);

 private:
  std::vector<double> times_;
  std::size_t next_ = 0;
};

// Which camera frames go to frames/ (outputs.frames or RunOptions::write_frames):
// every one, or with RunOptions::frame_times only the frame each camera shows
// at each of those times (the last at or before it, while the next is not yet
// due: none while the camera is off). Times from the start, as snapshots'.
class FrameWriter {
 public:
  // Makes frames/ when frames are written.
  FrameWriter(const Scenario& scenario, const RunOptions& options);
  void on_frame(const world::CameraFrame& frame, double stamp, double rel, const RunRecorder& recorder) const;

 private:
  bool wanted(const std::string& camera, double rel) const;
  bool on_;
  std::vector<double> times_;
  std::map<std::string, double> period_s_;
};

}  // namespace scenarios
