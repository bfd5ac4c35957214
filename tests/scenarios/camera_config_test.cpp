// The scenario's `cameras:` list (cameras/camera_config.h via load_scenario):
// defaults, the two pose forms and the two intrinsics forms, and every kind
// of bad input naming its key and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cameras/calibration_file.h"
#include "scenarios/scenario.h"
#include "world/input_error.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;

namespace {

// A 10 m x 2 m corridor centred on the origin (floor y in -1..1).
std::string scenario_with(const std::string& cameras, const std::string& extra = "") {
  return "name: t\nworld: {generator: corridor, params: {length: 10, width: 2}}\nrobot: {start: [0, 0, 0]}\n"
         "localizers:\n  - {name: a}\n" +
         extra + "cameras:\n" + cameras;
}

// On the south wall, 2.4 m up, looking across the corridor.
const std::string kGood = "  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0]}\n";

fs::path write(const std::string& text) {
  const fs::path dir = testing_util::scratch_dir("camera_config_test");
  fs::create_directories(dir);
  const fs::path p = dir / "s.yaml";
  std::ofstream(p) << text;
  return p;
}

scenarios::Scenario load(const std::string& text) { return scenarios::load_scenario(write(text).string()); }

world::InputError error_of(const std::string& text) {
  try {
    load(text);
  } catch (const world::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return world::InputError("", 0, "", "");
}

}  // namespace

TEST(CameraConfig, LookAtWithDefaults) {
  const auto s = load(scenario_with(kGood));
  ASSERT_EQ(s.cameras.size(), 1u);
  const cameras::CameraConfig& c = s.cameras[0];
  EXPECT_EQ(c.id, "hall");
  EXPECT_DOUBLE_EQ(c.rate_hz, 10.0);
  EXPECT_EQ(c.detector, cameras::CameraConfig::Detector::kRendered);
  EXPECT_DOUBLE_EQ(c.pixel_noise_px, 0.3);
  EXPECT_DOUBLE_EQ(c.image_noise, 0.0);
  EXPECT_TRUE(c.enabled);
  // 640 x 480, 90 degrees: fx = 320 / tan(45 deg) = 320, centre (319.5, 239.5).
  EXPECT_EQ(c.intrinsics.width, 640);
  EXPECT_EQ(c.intrinsics.height, 480);
  EXPECT_NEAR(c.intrinsics.fx, 320.0, 1e-9);
  EXPECT_NEAR(c.intrinsics.cy, 239.5, 1e-9);
  EXPECT_TRUE((c.pose.position - Eigen::Vector3d(0, -0.9, 2.4)).norm() < 1e-12);
  // The look-at point projects to the image centre.
  const auto centre = c.camera().project({0.0, 0.5, 0.0});
  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR(centre->x(), 319.5, 1e-9);
  EXPECT_NEAR(centre->y(), 239.5, 1e-9);
}

TEST(CameraConfig, AnglesFocalLengthsAndOptions) {
  const auto s = load(scenario_with(
      "  - {id: a, position: [-3, -0.9, 2.4], yaw_deg: 90, pitch_deg: 60, width: 320, height: 240,\n"
      "     fx: 200, fy: 210, cx: 150, k1: -0.1, k2: 0.02, rate: 5, detector: analytic, pixel_noise: 0.5,\n"
      "     enabled: false, latency: 0.3}\n" +
      kGood));
  ASSERT_EQ(s.cameras.size(), 2u);
  const cameras::CameraConfig& c = s.cameras[0];
  EXPECT_DOUBLE_EQ(c.intrinsics.fx, 200.0);
  EXPECT_DOUBLE_EQ(c.intrinsics.fy, 210.0);
  EXPECT_DOUBLE_EQ(c.intrinsics.cx, 150.0);
  EXPECT_DOUBLE_EQ(c.intrinsics.cy, 119.5);  // default: the image centre
  EXPECT_DOUBLE_EQ(c.intrinsics.k1, -0.1);
  EXPECT_DOUBLE_EQ(c.rate_hz, 5.0);
  EXPECT_DOUBLE_EQ(c.latency_s, 0.3);
  EXPECT_DOUBLE_EQ(s.cameras[1].latency_s, 0.0);  // default
  EXPECT_EQ(c.detector, cameras::CameraConfig::Detector::kAnalytic);
  EXPECT_DOUBLE_EQ(c.pixel_noise_px, 0.5);
  EXPECT_FALSE(c.enabled);
  // Yaw 90 deg, 60 deg down: the optical axis is (0, cos 60, -sin 60).
  const Eigen::Vector3d axis = c.pose.world_from_camera.col(2);
  EXPECT_NEAR(axis.x(), 0.0, 1e-12);
  EXPECT_NEAR(axis.y(), 0.5, 1e-12);
  EXPECT_NEAR(axis.z(), -std::sqrt(3.0) / 2.0, 1e-12);
}

TEST(CameraConfig, EmptyListMeansNoCameras) {
  EXPECT_TRUE(load(scenario_with("  []\n")).cameras.empty());
}

// `camera_layout` picks a named subset of `cameras` (the study's one key),
// in the order of `cameras`; without it every camera runs.
TEST(CameraConfig, CameraLayoutPicksANamedSubset) {
  const std::string two = kGood + "  - {id: door, position: [3, -0.9, 2.4], look_at: [3, 0.5, 0]}\n";
  const std::string layouts = "camera_layouts: {\"0\": [], back: [door, hall], front: [hall]}\n";
  EXPECT_EQ(load(scenario_with(two, layouts)).cameras.size(), 2u);
  EXPECT_TRUE(load(scenario_with(two, layouts + "camera_layout: \"0\"\n")).cameras.empty());
  const auto back = load(scenario_with(two, layouts + "camera_layout: back\n")).cameras;
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].id, "hall");
  EXPECT_EQ(back[1].id, "door");
  const auto front = load(scenario_with(two, layouts + "camera_layout: front\n")).cameras;
  ASSERT_EQ(front.size(), 1u);
  EXPECT_EQ(front[0].id, "hall");
}

// `camera_calibration` is --calibration as a key (so a sweep can vary it),
// relative to the scenario; `truth` is the simulator's cameras.
TEST(CameraConfig, CameraCalibrationKeyGivesEveryCameraTheFile) {
  const scenarios::Scenario plain = load(scenario_with(kGood));
  cameras::CalibrationFile file;
  file.source = "test";
  file.pose_source = "truth";
  cameras::CameraCalibration cal;
  cal.name = "hall";
  cal.method = "tsai";
  cal.pairs = 200;
  cal.camera = plain.cameras[0].camera();
  cal.detection_model.kind = cameras::DetectionModel::Kind::kGaussian;
  cal.detection_model.covariance = Eigen::Matrix2d::Identity() * 0.02 * 0.02;
  file.cameras.push_back(cal);
  const fs::path dir = testing_util::scratch_dir("camera_config_test");
  fs::create_directories(dir);
  cameras::write_calibration_file((dir / "cal.yaml").string(), file);

  EXPECT_TRUE(load(scenario_with(kGood, "camera_calibration: truth\n")).calibrations.empty());
  const auto with_file = load(scenario_with(kGood, "camera_calibration: cal.yaml\n")).calibrations;
  ASSERT_EQ(with_file.count("hall"), 1u);
  EXPECT_DOUBLE_EQ(with_file.at("hall").detection_model.covariance(0, 0), 0.02 * 0.02);
  const world::InputError e = error_of(scenario_with(kGood, "camera_calibration: missing.yaml\n"));
  EXPECT_NE(std::string(e.what()).find("missing.yaml"), std::string::npos) << e.what();
}

TEST(CameraConfig, MissRateForAnalyticCameras) {
  const auto cams = load(scenario_with(
      "  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], detector: analytic, miss_rate: 0.25}\n")).cameras;
  ASSERT_EQ(cams.size(), 1u);
  EXPECT_DOUBLE_EQ(cams[0].miss_rate, 0.25);
  EXPECT_DOUBLE_EQ(load(scenario_with(kGood)).cameras[0].miss_rate, 0.0);
}

TEST(CameraConfig, BadInputNamesTheKey) {
  struct Case {
    std::string cameras, extra, key, says;
  };
  const std::vector<Case> cases{
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], zoom: 2}\n", "", "cameras[0].zoom", ""},
      {"  - {position: [0, -0.9, 2.4], look_at: [0, 0.5, 0]}\n", "", "cameras[0].id", ""},
      {"  - {id: 'a b', position: [0, -0.9, 2.4], look_at: [0, 0.5, 0]}\n", "", "cameras[0].id", "letters"},
      {kGood + kGood, "", "cameras[1].id", "duplicate camera id 'hall'"},
      {"  - {id: hall, position: [0, -0.9], look_at: [0, 0.5, 0]}\n", "", "cameras[0].position", "[x, y, z]"},
      {"  - {id: hall, position: [0, -0.9, 2.4]}\n", "", "cameras[0]", "look_at"},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], yaw_deg: 90}\n", "", "cameras[0]", "not both"},
      {"  - {id: hall, position: [0, -0.9, 2.4], yaw_deg: 90}\n", "", "cameras[0].pitch_deg", ""},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], hfov_deg: 180}\n", "", "cameras[0].hfov_deg",
       ""},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], hfov_deg: 60, fx: 300, fy: 300}\n", "",
       "cameras[0].hfov_deg", "not both"},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], fx: 300}\n", "", "cameras[0].fy", ""},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], width: 8}\n", "", "cameras[0].width",
       "16..4096"},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], k1: 3}\n", "", "cameras[0].k1", ""},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], rate: 0}\n", "", "cameras[0].rate", ""},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], rate: 200}\n", "", "cameras[0].rate", ""},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], rate: fast}\n", "", "cameras[0].rate", ""},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], latency: -0.1}\n", "", "cameras[0].latency", ""},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], detector: neural}\n", "",
       "cameras[0].detector", "rendered or analytic"},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], pixel_noise: -1}\n", "",
       "cameras[0].pixel_noise", ""},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], detector: analytic, image_noise: 2}\n", "",
       "cameras[0].image_noise", "rendered"},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], enabled: maybe}\n", "", "cameras[0].enabled",
       ""},
      // Looking up at the (absent) ceiling: no floor in view.
      {"  - {id: sky, position: [0, -0.9, 2.4], look_at: [0, 0.5, 5]}\n", "", "cameras[0]", "camera 'sky' sees no floor"},
      {"  {id: hall}\n", "", "cameras", ""},
      {kGood, "events:\n  - {time: 1, kind: camera_off, camera: hal}\n", "events[0].camera",
       "expected the id of a camera in cameras (hall), got 'hal'"},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], miss_rate: 0.5}\n", "", "cameras[0].miss_rate",
       "analytic"},
      {"  - {id: hall, position: [0, -0.9, 2.4], look_at: [0, 0.5, 0], detector: analytic, miss_rate: 1}\n", "",
       "cameras[0].miss_rate", ""},
      {kGood, "camera_layout: one\n", "camera_layout", "camera_layouts"},
      {kGood, "camera_layouts: {one: [hall]}\ncamera_layout: two\n", "camera_layout",
       "expected one of camera_layouts' names (one), got 'two'"},
      {kGood, "camera_layouts: {one: [hal]}\n", "camera_layouts.one[0]",
       "expected the id of a camera in cameras (hall), got 'hal'"},
      {kGood, "camera_layouts: {one: [hall, hall]}\n", "camera_layouts.one[1]", "listed twice"},
      {kGood, "camera_layouts: {one: hall}\n", "camera_layouts.one", ""},
      // An event must name a camera of the layout in use.
      {kGood, "camera_layouts: {none: []}\ncamera_layout: none\nevents:\n  - {time: 1, kind: camera_off, camera: hall}\n",
       "events[0].camera", "(none)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.cameras + c.extra);
    const world::InputError e = error_of(scenario_with(c.cameras, c.extra));
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
  }
}
