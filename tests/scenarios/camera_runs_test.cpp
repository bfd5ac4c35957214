// scenarios/office_cameras.yaml end to end: rendered frames -> marker
// detector -> floor detections in events.csv, near the true robot position;
// and the analytic fast path agreeing with the rendered one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

#include "run_folder/events_csv.h"
#include "sim/stream_loop.h"
#include "run_folder/metrics_csv.h"
#include "scenarios/camera_wiring.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "sim/camera_sensors.h"
#include "sim/simulator.h"

namespace fs = std::filesystem;

namespace {

// Per process: several builds' test runs may share /tmp at once.
fs::path scratch_run(const std::string& tag) {
  return fs::temp_directory_path() / ("dsmcl_run_office_cameras_" + tag + "_" + std::to_string(::getpid()));
}

std::string scenario_path() { return std::string(DSMCL_SOURCE_DIR) + "/scenarios/office_cameras.yaml"; }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? -1.0 : v[v.size() / 2];
}

}  // namespace

TEST(OfficeCameras, DetectionsInBothCamerasNearTheTruePosition) {
  const auto s = scenarios::load_scenario(scenario_path());
  scenarios::RunOptions ro;
  ro.out_dir = scratch_run("full").string();
  ro.overwrite = true;
  ro.progress = false;
  scenarios::run_scenario(s, ro);

  // True positions by time (t rounded to milliseconds), from the first localizer's rows.
  std::map<long, Eigen::Vector2d> truth;
  for (const run_folder::MetricsRow& r :
       run_folder::rows_of(run_folder::read_metrics_csv(ro.out_dir + "/metrics.csv"), "likelihood_field"))
    truth[std::lround(r.t * 1000.0)] = {r.truth.x, r.truth.y};
  ASSERT_FALSE(truth.empty());

  std::map<std::string, std::vector<double>> errors;  // per camera, metres
  int west_while_off = 0;
  for (const run_folder::EventsCsvRow& row : run_folder::read_events_csv(ro.out_dir + "/events.csv")) {
    const world::Event& e = row.event;
    if (e.kind != "detection") continue;
    const double t = e.stamp;
    // Laser and cameras both run at 10 Hz from t = 0: every detection has a row at its stamp.
    const auto it = truth.find(std::lround(t * 1000.0));
    ASSERT_NE(it, truth.end()) << "no true pose at t = " << t;
    errors[e.source].push_back((Eigen::Vector2d(e.x, e.y) - it->second).norm());
    if (e.source == "west" && t >= 10.0 && t < 15.0) ++west_while_off;  // camera_off at 10, camera_on at 15
  }
  ASSERT_EQ(errors.size(), 2u);  // west and east, nothing else
  for (const auto& [camera, e] : errors) {
    SCOPED_TRACE(camera);
    // Each camera sees the robot for several seconds at 10 Hz.
    EXPECT_GE(e.size(), 50u);
    EXPECT_LE(median(e), 0.05);  // issue: ~0.15 m; measured: a few millimetres
    std::printf("%s: %zu detections, median floor error %.4f m\n", camera.c_str(), e.size(), median(e));
  }
  EXPECT_EQ(west_while_off, 0);
  // Frames are written only when asked.
  EXPECT_FALSE(fs::exists(ro.out_dir + "/frames"));
  fs::remove_all(ro.out_dir);
}

namespace {

// A short run with cheap localizers (tracking from the start, both likelihood
// field): the global phase of the shipped pair would dominate a short run.
std::string run_events(const std::vector<std::string>& sets, const std::string& tag) {
  scenarios::LoadOptions lo;
  lo.overrides = {"init.mode=pose", "init.pose=[1.5, 5.4, 0.0]", "localizers.1.laser_model=likelihood_field"};
  lo.overrides.insert(lo.overrides.end(), sets.begin(), sets.end());
  const auto s = scenarios::load_scenario(scenario_path(), lo);
  scenarios::RunOptions ro;
  ro.out_dir = scratch_run(tag).string();
  ro.overwrite = true;
  ro.progress = false;
  scenarios::run_scenario(s, ro);
  std::stringstream ss;
  ss << std::ifstream(ro.out_dir + "/events.csv").rdbuf();
  fs::remove_all(ro.out_dir);
  return ss.str();
}

int detections_in(const std::string& events) {
  int n = 0;
  for (std::size_t at = events.find(",detection,"); at != std::string::npos; at = events.find(",detection,", at + 1))
    ++n;
  return n;
}

}  // namespace

// Detector training, image noise and detections are all seeded.
TEST(OfficeCameras, SameSeedSameDetections) {
  const std::string a = run_events({"duration=8"}, "a"), b = run_events({"duration=8"}, "b");
  EXPECT_GT(detections_in(a), 40);  // the west camera sees the robot from t = 0.6 s at 10 Hz
  EXPECT_EQ(a, b);
}

// detector: analytic reaches events.csv straight from the simulator.
TEST(OfficeCameras, AnalyticCamerasRecordDetections) {
  const std::string e = run_events({"duration=8", "cameras.0.detector=analytic", "cameras.0.image_noise=0",
                                    "cameras.1.detector=analytic", "cameras.1.image_noise=0"},
                                   "analytic");
  EXPECT_GT(detections_in(e), 40);
  EXPECT_NE(e.find(",detection,west,"), std::string::npos);
}

// Where both see the robot, the rendered path's marker centre (pixels only)
// and the analytic path's (true centre + 0.3 px noise) agree within 1 px on
// average; the same frames the run uses, first 25 s (the west camera's pass,
// with its lens distortion).
TEST(OfficeCameras, AnalyticAndRenderedDetectionsAgree) {
  scenarios::LoadOptions lo;
  lo.overrides = {"duration=25"};
  const auto s = scenarios::load_scenario(scenario_path(), lo);
  cameras::CameraPipeline pipeline(scenarios::camera_setup(s));
  sim::Simulator simulator(s.sim);
  scenarios::attach_cameras(pipeline, simulator);
  const cameras::RobotAppearance robot = sim::robot_appearance(s.sim.robots[0].robot);
  std::map<std::string, std::unique_ptr<sim::AnalyticCamera>> analytic;
  for (cameras::CameraConfig c : s.cameras) {
    c.detector = cameras::CameraConfig::Detector::kAnalytic;
    c.image_noise = 0.0;
    analytic[c.id] = std::make_unique<sim::AnalyticCamera>(c, s.geometry, robot, s.seed);
  }
  double pixel_sum = 0.0;
  int both = 0, rendered_only = 0, analytic_only = 0;
  sim::for_each_measurement(simulator, [&](const world::Measurement& m) {
    const auto* frame = std::get_if<world::CameraFrame>(&m);
    if (!frame) return;
    const auto r = pipeline.detect(*frame);
    const auto a = analytic.at(frame->camera_id)->detect(simulator.scene());
    if (r && a) {
      pixel_sum += (r->pixel - a->marker->centre).norm();
      ++both;
    } else if (r) {
      ++rendered_only;
    } else if (a) {
      ++analytic_only;
    }
  });
  std::printf("rendered vs analytic: %d frames both, mean %.3f px apart; rendered only %d, analytic only %d\n", both,
              pixel_sum / std::max(both, 1), rendered_only, analytic_only);
  ASSERT_GE(both, 50);
  EXPECT_LT(pixel_sum / both, 1.0);
  // Where the analytic path says the marker is clearly visible (>= 80 % in
  // the image, >= 8 px) the rendered detector finds it (the issue asks 99 %).
  EXPECT_LE(analytic_only, both / 50 + 1);
  // The rendered detector also finds markers cut by the image edge or a door
  // frame, which the analytic path does not claim to see (measured: 7 of 110 in 25 s).
  EXPECT_LE(rendered_only, both / 5);
}
