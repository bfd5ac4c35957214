#pragma once
// The consumers a run attaches to the run loop (private to the runner), in
// the order they are given each measurement:
//   RunWindow      the stream's first stamp, seconds from it, the stop time
//   CameraInput    camera observations to the localizers (camera_input.h)
//   LogRecording   the stream as a CARMEN log (RunOptions::record_log)
//   FrameRecording camera frames to frames/
//   LocalizerFeed  each robot's odometry and scans to its localizers, metrics rows,
//                  snapshots, progress, events to events.csv
// Each charges its wall time to its stage of the run's profile.

#include <Eigen/Core>
#include <optional>
#include <sstream>
#include <vector>

#include "camera_input.h"
#include "localizer_run.h"
#include "run_outputs.h"
#include "run_window.h"
#include "cameras/camera_pipeline.h"
#include "scenarios/recorder.h"
#include "scenarios/run_profile.h"
#include "scenarios/runner.h"
#include "scenarios/snapshot.h"
#include "sim/logs/carmen_writer.h"
#include "sim/stream_loop.h"
#include "world/distance_field.h"

namespace scenarios {

class LogRecording : public sim::StreamConsumer {
 public:
  LogRecording(sim::StageClock& clock, RunProfile& profile) : writer_(text_), clock_(clock), profile_(profile) {}
  void consume(const world::Measurement& m) override;
  std::string text() const { return text_.str(); }

 private:
  std::ostringstream text_;  // written to its file when the run ends
  sim::CarmenLogWriter writer_;
  sim::StageClock& clock_;
  RunProfile& profile_;
};

class FrameRecording : public sim::StreamConsumer {
 public:
  FrameRecording(const Scenario& scenario, const RunOptions& options, const RunWindow& window,
                 const RunRecorder& recorder, sim::StageClock& clock, RunProfile& profile)
      : frames_(scenario, options), window_(window), rec_(recorder), clock_(clock), profile_(profile) {}
  void consume(const world::Measurement& m) override;

 private:
  const FrameWriter frames_;
  const RunWindow& window_;
  const RunRecorder& rec_;
  sim::StageClock& clock_;
  RunProfile& profile_;
};

// The localizers' side of the run: every one fed the identical stream.
class LocalizerFeed : public sim::StreamConsumer {
 public:
  struct Parts {
    const Scenario& scenario;
    const RunOptions& options;
    const RunWindow& window;
    std::vector<LocalizerRun>& localizers;
    RunRecorder& recorder;
    CameraInput& camera_input;
    cameras::CameraPipeline* cameras;  // may be null (a log without cameras)
    const TeamInput* team;             // a team's (its sightings for the snapshots), else null
    sim::StageClock& clock;
    RunProfile& profile;
    double& localizers_s;  // every call into the localizers
  };
  LocalizerFeed(const Parts& parts, double end_s);
  void consume(const world::Measurement& m) override;
  std::size_t laser_scans() const { return laser_scans_; }
  // A team's scans of one stamp are held and updated together, in parallel
  // (each robot's filters are independent between sightings; the bits are
  // the serial order's): the held ones are updated before `m` when `m` is
  // not another robot's odometry, reference pose or scan of that stamp.
  // TeamScanBatch calls it ahead of the other consumers; the run, at the end
  // (with no measurement).
  void update_held_scans(const world::Measurement* m);

 private:
  struct HeldScan {
    world::LaserScan scan;
    std::optional<world::Pose2> truth;
  };
  void on_scan(const world::LaserScan& scan);
  void update_scans(const std::vector<HeldScan>& scans);
  void write_snapshots(const world::LaserScan& scan, double stamp, double rel);
  // A team's layers of robot k's picture (snapshot.h: TeammateLayer and the rest).
  void add_team_layers(SnapshotInput& in, const LocalizerRun& l, double stamp) const;
  void print_progress(double rel) const;

  Parts p_;
  const double end_s_;
  const world::DistanceField fit_field_;
  SnapshotSchedule snapshots_;
  SnapshotPainter painter_;
  const bool batch_;                                     // a team's: scans of one stamp updated together
  std::vector<HeldScan> held_;
  std::vector<world::LaserScan> last_scans_;             // each robot's, for its snapshot
  std::vector<std::optional<world::Pose2>> truths_;     // each robot's latest reference pose
  std::vector<std::vector<Eigen::Vector2d>> true_paths_;  // each robot's, at its scans
  std::size_t laser_scans_ = 0;
  double next_progress_ = 0.0;
};

}  // namespace scenarios

namespace scenarios {

// Ahead of the other consumers in a team's run: the feed's held scans are
// updated before anything that must come after them (a camera's
// observation of that stamp, the next stamp).
class TeamScanBatch : public sim::StreamConsumer {
 public:
  explicit TeamScanBatch(LocalizerFeed& feed) : feed_(feed) {}
  void consume(const world::Measurement& m) override { feed_.update_held_scans(&m); }

 private:
  LocalizerFeed& feed_;
};

}  // namespace scenarios
