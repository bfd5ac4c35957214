// Self-calibration end to end on scenarios/office_cameras.yaml (issue 12's
// "done when"): rendered frames -> marker detector -> pairs with the robot's
// position -> Tsai -> a camera within 0.5 px and 2 cm of the true one (with
// the true pose), 5 cm (with the robot's own estimate); the learned Gaussian
// against detections on held-out seeds; the file loading back into a scenario.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "cameras/floor_detection.h"
#include "scenarios/calibration_collector.h"
#include "scenarios/camera_wiring.h"
#include "scenarios/scenario.h"
#include "scenarios/self_calibration.h"
#include "scratch_dir.h"
#include "sim/camera_sensors.h"
#include "sim/logs/carmen_log.h"
#include "sim/logs/carmen_writer.h"
#include "world/input_error.h"

namespace scenarios {
namespace {

using cameras::calibrate_collection;
using cameras::CameraObservations;
using cameras::Collection;
using cameras::ObservedDetection;
using cameras::pose_source_name;
using cameras::PoseSource;

std::string office_cameras() { return std::string(DSMCL_SOURCE_DIR) + "/scenarios/office_cameras.yaml"; }

Scenario load(std::uint64_t seed, const std::string& calibration = "") {
  LoadOptions lo;
  lo.seed = seed;
  lo.calibration_file = calibration;
  return load_scenario(office_cameras(), lo);
}

std::map<std::string, cameras::PinholeCamera> true_cameras(const Scenario& s) {
  std::map<std::string, cameras::PinholeCamera> out;
  for (const auto& c : s.cameras) out.emplace(c.id, c.camera());
  return out;
}

cameras::CalibrationFile calibrate(const Scenario& s, PoseSource source, Collection* collection = nullptr,
                                   sim::CarmenLogWriter* record = nullptr) {
  SelfCalibrationOptions opt;
  opt.collector.pose_source = source;
  Collection c = collect_from_simulation(s, {}, opt, record);
  cameras::CalibrationFile f = calibrate_collection(c, true_cameras(s), &s.geometry, opt, s.file);
  if (collection) *collection = std::move(c);
  return f;
}

void print(const cameras::CalibrationFile& f) {
  for (const auto& c : f.cameras)
    for (const auto& m : c.comparison)
      std::printf("%s %-10s %s: reprojection %.3f px, floor %.4f m, fx %.2f, k1 %.4f %s\n", f.pose_source.c_str(),
                  c.name.c_str(), m.method.c_str(), m.reprojection_rms_px, m.floor_rms_m.value_or(NAN), m.fx, m.k1,
                  m.error.c_str());
}

TEST(SelfCalibration, OfficeCamerasFromTheTruePoseWithinHalfAPixelAndTwoCentimetres) {
  const Scenario s = load(1);
  Collection c;
  std::ostringstream log;
  sim::CarmenLogWriter writer(log);
  const cameras::CalibrationFile f = calibrate(s, PoseSource::kTruth, &c, &writer);
  print(f);
  ASSERT_EQ(f.cameras.size(), 2u);
  for (const auto& cam : f.cameras) {
    SCOPED_TRACE(cam.name);
    EXPECT_EQ(cam.method, "tsai");
    // The target, reached on the generated drive; with the true pose
    // only the detector can err grossly (a marker half hidden by the bench):
    // at most 2% of the pairs.
    EXPECT_EQ(cam.pairs + cam.outliers, 200u);
    EXPECT_LE(cam.outliers, 4u);
    EXPECT_LE(cam.reprojection_rms_px, 0.5);
    ASSERT_TRUE(cam.floor_rms_m);
    EXPECT_LE(*cam.floor_rms_m, 0.02);
    ASSERT_EQ(cam.comparison.size(), 3u);
    EXPECT_TRUE(cam.comparison[1].error.empty()) << cam.comparison[1].error;  // OpenCV
  }
  // The drive's log (CAMDET lines and reference poses) calibrates the same
  // cameras: the real-log path gives what the simulation gave.
  const std::string path = (testing_util::scratch_dir("self_calibration") / "drive.log").string();
  std::ofstream(path) << log.str();
  sim::CarmenLogPlayer player(path);
  SelfCalibrationOptions opt;
  const Collection from_log = collect_from_log(player, c.image_sizes, opt, nullptr);
  const cameras::CalibrationFile g = calibrate_collection(from_log, true_cameras(s), &s.geometry, opt, path);
  ASSERT_EQ(g.cameras.size(), 2u);
  for (const auto& a : f.cameras) {
    SCOPED_TRACE(a.name);
    const cameras::CameraCalibration* b = g.find(a.name);
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->pairs, a.pairs);
    EXPECT_EQ(b->detection_samples, a.detection_samples);
    EXPECT_NEAR(b->camera.intrinsics().fx, a.camera.intrinsics().fx, 1e-9);
    EXPECT_NEAR(b->camera.intrinsics().k1, a.camera.intrinsics().k1, 1e-12);
    EXPECT_LT((b->camera.pose().position - a.camera.pose().position).norm(), 1e-9);
    EXPECT_NEAR(*b->floor_rms_m, *a.floor_rms_m, 1e-9);
  }

  // Pairs are at least 0.2 m from the previous kept one.
  for (const auto& obs : c.cameras)
    for (std::size_t i = 1; i < obs.collector.pairs().size(); ++i)
      EXPECT_GE((obs.collector.pairs()[i].world - obs.collector.pairs()[i - 1].world).norm(), 0.2 - 1e-12);
}

TEST(SelfCalibration, OfficeCamerasFromTheRobotsOwnEstimateWithinFiveCentimetres) {
  const cameras::CalibrationFile f = calibrate(load(1), PoseSource::kEstimate);
  print(f);
  ASSERT_EQ(f.cameras.size(), 2u);
  for (const auto& cam : f.cameras) {
    SCOPED_TRACE(cam.name);
    EXPECT_EQ(cam.pairs + cam.outliers, 200u);
    EXPECT_LE(cam.outliers, 20u);  // a gross error of the estimate is rare
    ASSERT_TRUE(cam.floor_rms_m);
    EXPECT_LE(*cam.floor_rms_m, 0.05);
  }
}

// Issue 27, item 8: a camera with 100 ms of latency, the robot at 0.5 m/s,
// calibration from the robot's own estimate. Each pixel must be paired with
// where the robot was when the frame was captured: pairing it with the
// estimate of when the frame arrived put every pair some 5 cm ahead along
// the path (0.5 m/s times 0.1 s), a bias no number of pairs averages away.
// Rendered frames and the real detector. The same drive with a prompt camera
// (the same frames at the same stamps, the localizer fed the same stream)
// gives the true position at each stamp and the offset the estimate has of
// itself there: 1.3 cm along the path at this camera, by the old code and
// the new (the localizer's, not the pairing's). The late camera's pairs must
// carry no more than that: the old code's were 5.6 cm ahead, latency's share
// 4.3 cm (0.43 m/s times 0.1 s); now 1.3 cm, latency's share 0.4 mm.
TEST(SelfCalibration, EstimatePairsOfALateCameraAreTakenAtTheCaptureStamp) {
  const auto detections = [](double latency) {
    Scenario s = load(1);
    for (auto& c : s.cameras) c.latency_s = latency;
    SelfCalibrationOptions opt;
    opt.collector.pose_source = PoseSource::kEstimate;
    opt.collector.pairs.target_pairs = 100;  // half the drive: enough frames
    opt.speed = 0.5;
    return collect_from_simulation(s, {"west"}, opt).cameras.at(0).detections;
  };
  const std::vector<ObservedDetection> prompt = detections(0.0), late = detections(0.1);
  std::map<long, const ObservedDetection*> late_at;  // by stamp, milliseconds
  for (const auto& d : late) late_at[std::lround(d.stamp * 1000.0)] = &d;
  // Along the direction of travel at each stamp, from the true positions of
  // the frames 0.1 s before and after it (while moving).
  double late_along = 0.0, prompt_along = 0.0, speed = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 1; k + 1 < prompt.size(); ++k) {
    const auto it = late_at.find(std::lround(prompt[k].stamp * 1000.0));
    if (it == late_at.end()) continue;  // unconfident in one of the runs
    ASSERT_TRUE(prompt[k - 1].truth && prompt[k].truth && prompt[k + 1].truth);
    const double dt = prompt[k + 1].stamp - prompt[k - 1].stamp;
    const Eigen::Vector2d travel = *prompt[k + 1].truth - *prompt[k - 1].truth;
    if (dt > 0.25 || travel.norm() < 0.02) continue;  // a frame missing around it, or turning on the spot
    const Eigen::Vector2d along = travel.normalized();
    late_along += (it->second->reference - *prompt[k].truth).dot(along);
    prompt_along += (prompt[k].reference - *prompt[k].truth).dot(along);
    speed += travel.norm() / dt;
    ++n;
  }
  ASSERT_GT(n, 300u);
  late_along /= static_cast<double>(n), prompt_along /= static_cast<double>(n), speed /= static_cast<double>(n);
  std::printf("[ figures ] %zu pairs at %.3f m/s: mean offset along the path %.4f m with 0.1 s of latency, "
              "%.4f m without; latency's share %.4f m\n", n, speed, late_along, prompt_along, late_along - prompt_along);
  EXPECT_GT(speed, 0.4);
  EXPECT_LT(std::abs(late_along - prompt_along), 0.005);
}

// The learned Gaussian (fit on seed 1's drive) against the spread measured
// directly on seeds 2 and 3: detections through the calibrated camera minus
// the true position.
TEST(SelfCalibration, LearnedGaussianMatchesHeldOutSeedsWithinTenPercent) {
  const cameras::CalibrationFile f = calibrate(load(1), PoseSource::kTruth);
  std::map<std::string, std::vector<Eigen::Vector2d>> errors;
  for (std::uint64_t seed : {2u, 3u}) {
    Collection c;
    calibrate(load(seed), PoseSource::kTruth, &c);
    for (const auto& obs : c.cameras) {
      const cameras::CameraCalibration* cal = f.find(obs.camera);
      ASSERT_NE(cal, nullptr);
      for (const auto& d : obs.detections)
        if (auto p = cal->camera.back_project_to_plane(d.pixel, c.marker_height))
          errors[obs.camera].push_back(p->head<2>() - *d.truth);
    }
  }
  for (const auto& cam : f.cameras) {
    SCOPED_TRACE(cam.name);
    const auto& e = errors[cam.name];
    ASSERT_GT(e.size(), 500u);
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& x : e) mean += x;
    mean /= static_cast<double>(e.size());
    Eigen::Vector2d var = Eigen::Vector2d::Zero();
    for (const auto& x : e) var += (x - mean).cwiseAbs2();
    var /= static_cast<double>(e.size());
    const Eigen::Vector2d learned = cam.detection_model.covariance.diagonal().cwiseSqrt();
    std::printf("%s: learned sd (%.4f, %.4f) m, held-out seeds (%.4f, %.4f) m over %zu detections\n",
                cam.name.c_str(), learned.x(), learned.y(), std::sqrt(var.x()), std::sqrt(var.y()), e.size());
    EXPECT_NEAR(learned.x(), std::sqrt(var.x()), 0.1 * std::sqrt(var.x()));
    EXPECT_NEAR(learned.y(), std::sqrt(var.y()), 0.1 * std::sqrt(var.y()));
  }
}

TEST(SelfCalibration, CalibrationFileLoadsIntoTheScenarioAndReplacesTheTrueCamera) {
  const Scenario truth = load(1);
  const cameras::CalibrationFile f = calibrate(truth, PoseSource::kTruth);
  const auto dir = testing_util::scratch_dir("self_calibration");
  const std::string path = (dir / "calib.yaml").string();
  cameras::write_calibration_file(path, f);

  const Scenario s = load(1, path);
  ASSERT_EQ(s.calibrations.size(), 2u);
  cameras::CameraPipeline pipeline(scenarios::camera_setup(s));
  // A marker pixel of the east camera goes through the calibrated camera.
  const cameras::PinholeCamera& east = s.cameras[1].camera();
  const Eigen::Vector3d marker(14.5, 5.6, 0.405);
  const Eigen::Vector2d pixel = *east.project(marker);
  const auto d = pipeline.to_detection("east", {pixel, 20.0, 1.0}, 3.0);
  ASSERT_TRUE(d);
  EXPECT_LT((d->position - marker.head<2>()).norm(), 0.02);
  // The learned model's covariance (millimetres here, learned from the true
  // pose), not the one the simulator's pixel noise would give.
  const auto sim_noise = cameras::to_floor_detection(east, {pixel, 20.0, 1.0}, 0.405, s.cameras[1].pixel_noise_px, 3.0,
                                                     "east");
  ASSERT_TRUE(sim_noise);
  EXPECT_GT((d->covariance - sim_noise->covariance).norm(), 0.1 * sim_noise->covariance.norm());
  EXPECT_GT(d->covariance(0, 0), 0.0);
  EXPECT_LT(std::sqrt(d->covariance(0, 0)), 0.01);

  // A file lacking a camera of the scenario, or naming one it lacks.
  const auto expect_refused = [&](const cameras::CalibrationFile& file, const std::string& name,
                                  const std::string& message) {
    const std::string path = (dir / name).string();
    cameras::write_calibration_file(path, file);
    try {
      load(1, path);
      ADD_FAILURE() << name << " was accepted";
    } catch (const world::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  cameras::CalibrationFile west_only = f;
  west_only.cameras.pop_back();
  expect_refused(west_only, "west_only.yaml", "lacks camera 'east'");
  cameras::CalibrationFile extra = f;
  extra.cameras.push_back(f.cameras[0]);
  extra.cameras.back().name = "north";
  expect_refused(extra, "extra.yaml", "'north', which the scenario lacks");
}

TEST(CalibrationCollector, InterpolatesTheReferencePoseAtThePixelsStamp) {
  CollectorParams p;
  p.pairs.min_spacing_m = 0.0;
  CalibrationCollector c({"cam"}, p, nullptr);
  c.on_pixel("cam", 0.1, {10, 10});  // before any reference pose: waits, then is dropped
  c.on_measurement(world::GroundTruth{1.0, {1.0, 2.0, 0.0}});
  c.on_pixel("cam", 1.25, {20, 20});  // waits for the next reference pose
  c.on_pixel("other", 1.25, {20, 20});  // not collected
  c.on_measurement(world::GroundTruth{2.0, {2.0, 4.0, 0.0}});
  c.on_pixel("cam", 2.0, {30, 30});  // at a reference pose's stamp: that pose
  const CameraObservations* obs = c.camera("cam");
  ASSERT_NE(obs, nullptr);
  ASSERT_EQ(obs->detections.size(), 2u);
  EXPECT_NEAR(obs->detections[0].reference.x(), 1.25, 1e-12);
  EXPECT_NEAR(obs->detections[0].reference.y(), 2.5, 1e-12);
  EXPECT_EQ(obs->detections[1].reference, Eigen::Vector2d(2.0, 4.0));
  EXPECT_EQ(obs->collector.pairs()[0].world.z(), p.marker_height);
  EXPECT_EQ(obs->seen, 3u);
}

TEST(CalibrationCollector, ALatePixelIsPairedWithThePositionAtItsCaptureStamp) {
  // The robot drives +x at 0.5 m/s; reference poses and odometry every
  // 0.1 s from 1.0 to 1.4 s; a pixel captured at 1.2 s arrives after them
  // all (0.2 s of latency). Both sources pair it with (3.1, 5.2), where the
  // robot was at 1.2 s, not (3.2, 5.2), where it is now.
  const Scenario s = load(1);
  for (PoseSource source : {PoseSource::kTruth, PoseSource::kEstimate}) {
    SCOPED_TRACE(pose_source_name(source));
    auto mcl = std::make_unique<localization::Mcl>(s.localizers.front().config, s.map, 7);
    mcl->initialize_gaussian({3.0, 5.2, 0.0}, Eigen::Matrix3d::Zero());
    CollectorParams p;
    p.pose_source = source;
    CalibrationCollector c({"west"}, p, std::move(mcl));
    for (int k = 0; k <= 4; ++k) {
      c.on_measurement(world::GroundTruth{1.0 + 0.1 * k, {3.0 + 0.05 * k, 5.2, 0.0}});
      c.on_measurement(world::OdometryReading{1.0 + 0.1 * k, {0.05 * k, 0.0, 0.0}});
    }
    c.on_pixel("west", 1.2, {100, 100});
    const CameraObservations* obs = c.camera("west");
    ASSERT_EQ(obs->detections.size(), 1u);
    EXPECT_NEAR(obs->detections[0].reference.x(), 3.1, 1e-9);
    EXPECT_NEAR(obs->detections[0].reference.y(), 5.2, 1e-9);
    ASSERT_TRUE(obs->detections[0].truth);
    EXPECT_NEAR(obs->detections[0].truth->x(), 3.1, 1e-9);
  }
}

TEST(CalibrationCollector, EstimateSourceDropsPixelsWhileTheLocalizerIsUnsure) {
  const Scenario s = load(1);
  auto mcl = std::make_unique<localization::Mcl>(s.localizers.front().config, s.map, 7);
  mcl->initialize_global();  // spread over the whole office: unsure
  CollectorParams p;
  p.pose_source = PoseSource::kEstimate;
  CalibrationCollector c({"west"}, p, std::move(mcl));
  c.on_pixel("west", 0.0, {100, 100});
  EXPECT_EQ(c.camera("west")->unconfident, 1u);
  EXPECT_TRUE(c.camera("west")->detections.empty());
  EXPECT_THROW(CalibrationCollector({"west"}, p, nullptr), std::invalid_argument);
}

TEST(SelfCalibration, ACameraThatNeverSawTheRobotIsAnInputErrorNamingIt) {
  Collection c;
  c.image_sizes["west"] = {480, 360};
  CalibrationCollector collector({"west"}, {}, nullptr);
  c.cameras = collector.cameras();
  SelfCalibrationOptions opt;
  try {
    calibrate_collection(c, {}, nullptr, opt, "scenario.yaml");
    FAIL();
  } catch (const world::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "scenario.yaml: 'cameras.west': never saw the robot: no calibration pairs");
  }
}

}  // namespace
}  // namespace scenarios
