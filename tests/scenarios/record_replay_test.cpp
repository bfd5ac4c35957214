// The real-log path for cameras (issue 13): a paper_office run with
// calibrated cameras, recorded as a CARMEN log (dsmcl run --record-log), then
// replayed from the log alone (dsmcl replay --calibration): the log's
// CAMDET / CAMNODET lines through the calibration file's cameras. Plugging a
// real log in place of the simulator then works for cameras too.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cameras/calibration_file.h"
#include "scenarios/camera_wiring.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "scratch_dir.h"
#include "sim/logs/carmen_log.h"

namespace scenarios {
namespace {

// The scenario's true cameras as a calibration file, with a 3 cm detection
// model (the calibration itself is tested in self_calibration_test).
cameras::CalibrationFile true_cameras(const Scenario& s) {
  cameras::CalibrationFile f;
  f.source = s.file;
  f.pose_source = "truth";
  for (const auto& c : s.cameras) {
    cameras::CameraCalibration cal;
    cal.name = c.id;
    cal.method = "tsai";
    cal.pairs = 200;
    cal.camera = c.camera();
    cal.detection_model.kind = cameras::DetectionModel::Kind::kGaussian;
    cal.detection_model.covariance = Eigen::Matrix2d::Identity() * 0.03 * 0.03;
    f.cameras.push_back(cal);
  }
  return f;
}

TEST(RecordReplay, PaperOfficeFromItsLogGivesTheRunsFigures) {
  const auto dir = testing_util::scratch_dir("record_replay");
  const std::string scenario = std::string(DSMCL_SOURCE_DIR) + "/scenarios/paper_office.yaml";
  const std::string calibration = (dir / "calib.yaml").string();
  {
    const Scenario plain = load_scenario(scenario);
    cameras::write_calibration_file(calibration, true_cameras(plain));
  }
  LoadOptions lo;
  lo.overrides = {"outputs.snapshot_times=[]"};
  lo.calibration_file = calibration;
  const Scenario s = load_scenario(scenario, lo);
  RunOptions ro;
  ro.out_dir = (dir / "run").string();
  ro.overwrite = true;
  ro.progress = false;
  ro.record_log = (dir / "run.log").string();
  const RunResult run = run_scenario(s, ro);

  // The replay: the log's stream and camera lines, the cameras of the file,
  // the scenario's map and localizers (the sim's range_min: CARMEN lines do
  // not carry it).
  sim::CarmenLogOptions options;
  options.range_min = s.sim.robots[0].laser.range_min;
  sim::CarmenLogPlayer player(ro.record_log, options);
  cameras::CameraPipeline pipeline(cameras::load_calibration_file(calibration), s.map);
  RunOptions replay_options = ro;
  replay_options.out_dir = (dir / "replay").string();
  replay_options.record_log.clear();
  const RunResult replay = run_source(player, s, replay_options, &pipeline);

  ASSERT_EQ(replay.localizers, run.localizers);
  for (std::size_t i = 0; i < run.localizers.size(); ++i) {
    const LocalizerSummary& a = run.summaries[i];
    const LocalizerSummary& b = replay.summaries[i];
    SCOPED_TRACE(run.localizers[i]);
    std::printf("%s: converged at %.1f s in the run, %.1f s in the replay; final error %.4f / %.4f m; "
                "%zu / %zu detections, %zu / %zu empty frames\n",
                run.localizers[i].c_str(), a.converged_at_s.value_or(NAN), b.converged_at_s.value_or(NAN),
                a.final_error_m, b.final_error_m, a.detections_applied, b.detections_applied,
                a.negative_frames_applied, b.negative_frames_applied);
    // The same camera evidence, at the same times.
    EXPECT_EQ(b.detections_applied, a.detections_applied);
    EXPECT_EQ(b.negative_frames_applied, a.negative_frames_applied);
    EXPECT_EQ(b.first_detection_s, a.first_detection_s);
    ASSERT_TRUE(a.converged_at_s && b.converged_at_s);
    // Within one detection period (10 Hz), and the same error within noise.
    EXPECT_LE(std::abs(*b.converged_at_s - *a.converged_at_s), 0.1 + 1e-9);
    EXPECT_NEAR(b.final_error_m, a.final_error_m, 0.02);
    if (!run.summaries[i].rmse_after_convergence_m) continue;
    EXPECT_NEAR(*b.rmse_after_convergence_m, *a.rmse_after_convergence_m, 0.01);
  }
  // Without negative detections nothing differs at all: the log carries the
  // stream to the last bit. (Negative ones see through the log's map, not the
  // world's furniture, so their weights differ slightly.)
  for (std::size_t i = 0; i < run.localizers.size(); ++i) {
    if (run.localizers[i] != "laser" && run.localizers[i] != "laser+cameras") continue;
    EXPECT_EQ(replay.summaries[i].final_error_m, run.summaries[i].final_error_m) << run.localizers[i];
  }
}

}  // namespace
}  // namespace scenarios
