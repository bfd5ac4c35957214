// The calibration file: what is written loads back to the very same camera
// and model; bad files fail naming file, line and key.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "cameras/calibration_file.h"
#include "scratch_dir.h"
#include "world/input_error.h"

namespace cameras {
namespace {

CalibrationFile example() {
  CalibrationFile f;
  f.source = "scenarios/office_cameras.yaml";
  f.pose_source = "estimate";
  f.marker_height = 0.405;
  CameraCalibration c;
  c.name = "west";
  c.method = "tsai";
  c.pairs = 200;
  c.reprojection_rms_px = 0.31;
  c.floor_rms_m = 0.0042;
  CameraIntrinsics k = CameraIntrinsics::from_hfov(480, 360, 1.5707963267948966);
  k.k1 = -0.0498765432101234;
  c.camera = PinholeCamera(k, CameraPose::look_at({4.0, 4.3, 2.4}, {4.0, 5.8, 0.0}));
  c.detection_model.kind = DetectionModel::Kind::kProjected;
  c.detection_model.pixel_sigma_px = 0.4123456789;
  c.detection_model.floor_sigma_m = 0.0031;
  c.detection_model.mean = {0.001, -0.002};
  c.detection_model.covariance << 2e-5, 1e-6, 1e-6, 3e-5;
  c.heldout_gaussian = 5.5;
  c.heldout_projected = 6.25;
  c.detection_samples = 1234;
  MethodReport r;
  r.method = "opencv";
  r.reprojection_rms_px = 0.32;
  r.floor_rms_m = 0.005;
  c.comparison.push_back(r);
  MethodReport bad;
  bad.method = "homography";
  bad.error = "the pairs lie on a line: 0.01 m across it";
  c.comparison.push_back(bad);
  f.cameras.push_back(c);
  CameraCalibration real = c;
  real.name = "east";
  real.floor_rms_m.reset();  // a real camera: no truth
  real.heldout_gaussian.reset();
  f.cameras.push_back(real);
  return f;
}

std::string write(const std::string& name, const std::string& text) {
  const auto path = (testing_util::scratch_dir("calibration_file") / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(CalibrationFile, LoadsBackTheSameCamerasBitForBit) {
  const CalibrationFile f = example();
  const auto path = (testing_util::scratch_dir("calibration_file") / "calib.yaml").string();
  write_calibration_file(path, f);
  const CalibrationFile g = load_calibration_file(path);
  ASSERT_EQ(g.cameras.size(), 2u);
  EXPECT_EQ(g.source, f.source);
  EXPECT_EQ(g.pose_source, "estimate");
  for (std::size_t i = 0; i < 2; ++i) {
    const auto &a = f.cameras[i], &b = g.cameras[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_TRUE(a.camera.intrinsics() == b.camera.intrinsics());
    EXPECT_EQ(a.camera.pose().position, b.camera.pose().position);
    EXPECT_EQ(a.camera.pose().world_from_camera, b.camera.pose().world_from_camera);
    EXPECT_EQ(a.detection_model.kind, b.detection_model.kind);
    EXPECT_EQ(a.detection_model.pixel_sigma_px, b.detection_model.pixel_sigma_px);
    EXPECT_EQ(a.detection_model.floor_sigma_m, b.detection_model.floor_sigma_m);
    EXPECT_EQ(a.detection_model.mean, b.detection_model.mean);
    EXPECT_EQ(a.detection_model.covariance, b.detection_model.covariance);
    EXPECT_EQ(a.pairs, b.pairs);
    EXPECT_EQ(a.heldout_projected, b.heldout_projected);
    EXPECT_EQ(a.detection_samples, b.detection_samples);
    ASSERT_EQ(b.comparison.size(), 2u);
    EXPECT_EQ(b.comparison[1].error, a.comparison[1].error);
  }
  EXPECT_FALSE(g.cameras[1].floor_rms_m);
  EXPECT_FALSE(g.cameras[1].heldout_gaussian);
  EXPECT_NE(g.find("east"), nullptr);
  EXPECT_EQ(g.find("north"), nullptr);
}

void expect_error(const std::string& text, const std::string& key_part) ;

// The joint refinement's keys (issue 32): standard deviations exactly,
// figures to their 4 digits, a sigma that is not known (null) as NaN; a file
// without them (written before) loads as the test above shows.
TEST(CalibrationFile, RefinementReportRoundTrips) {
  CalibrationFile f = example();
  CameraCalibration& c = f.cameras[0];
  c.lens_model = LensModel{true, false};
  c.heldout_rms_px = 0.4321;
  ModelSelection m;
  m.folds = 5;
  m.candidates = {{{false, false}, 0.52}, {{true, false}, 0.4321}, {{false, true}, 0.53}, {{true, true}, 0.4318}};
  m.chosen = 1;
  m.reason = "held-out RMS over 5 folds: k1 0.52 px, ...; \"k1 k2\" has fewer parameters";
  c.model_selection = m;
  CalibrationSigmas d;
  d.fx = 1.234567890123;
  d.fy = d.fx;
  d.cx = 0.75;
  d.cy = 0.0;
  d.k1 = 1e-3;
  d.k2 = 2e-4;
  d.position = {0.001, std::numeric_limits<double>::quiet_NaN(), 0.003};
  d.rotation = {1e-4, 2e-4, 3e-4};
  d.pixel_noise_px = 0.3;
  d.model = "k1 k2, principal point";
  c.standard_deviations = d;
  c.comparison[0].cx = 241.5;
  c.comparison[0].heldout_rms_px = 0.44;
  const CalibrationFile g = load_calibration_file(write("refined.yaml", format_calibration_file(f)));
  const CameraCalibration& b = g.cameras[0];
  ASSERT_TRUE(b.lens_model && b.model_selection && b.standard_deviations && b.heldout_rms_px);
  EXPECT_TRUE(b.lens_model->k2);
  EXPECT_FALSE(b.lens_model->principal_point);
  EXPECT_EQ(*b.heldout_rms_px, 0.4321);
  EXPECT_EQ(b.model_selection->folds, 5u);
  EXPECT_EQ(b.model_selection->chosen, 1u);
  EXPECT_EQ(b.model_selection->reason, m.reason);
  ASSERT_EQ(b.model_selection->candidates.size(), 4u);
  EXPECT_TRUE(b.model_selection->candidates[3].model.principal_point);
  EXPECT_EQ(b.model_selection->candidates[3].heldout_rms_px, 0.4318);
  const CalibrationSigmas& e = *b.standard_deviations;
  EXPECT_EQ(e.fx, d.fx);
  EXPECT_EQ(e.cx, d.cx);
  EXPECT_EQ(e.k2, d.k2);
  EXPECT_EQ(e.position.x(), d.position.x());
  EXPECT_TRUE(std::isnan(e.position.y()));
  EXPECT_EQ(e.rotation, d.rotation);
  EXPECT_EQ(e.pixel_noise_px, d.pixel_noise_px);
  EXPECT_EQ(e.model, d.model);
  EXPECT_EQ(*b.comparison[0].cx, 241.5);
  EXPECT_EQ(*b.comparison[0].heldout_rms_px, 0.44);
  EXPECT_FALSE(b.comparison[0].k2);
  EXPECT_FALSE(g.cameras[1].lens_model);  // the other camera: none written, none read
  // Bad values name their key.
  std::string text = format_calibration_file(f);
  const auto at = text.find("principal_point: centre}");
  ASSERT_NE(at, std::string::npos);
  expect_error(text.substr(0, at) + "principal_point: middle}" + text.substr(at + 24), "principal_point");
  std::string negative = format_calibration_file(f);
  const auto cx = negative.find("cx: 0.75");
  ASSERT_NE(cx, std::string::npos);
  expect_error(negative.replace(cx, 8, "cx: -0.75"), "cx");
}

void expect_error(const std::string& text, const std::string& key_part) {
  const auto path = write("bad.yaml", text);
  try {
    load_calibration_file(path);
    FAIL() << "accepted:\n" << text;
  } catch (const world::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(key_part), std::string::npos) << e.what();
  }
}

TEST(CalibrationFile, WithoutMarkerHeightTheDefaultRobotsPlane) {
  CalibrationFile f = example();
  f.marker_height = 0.5;
  std::string text = format_calibration_file(f);
  const auto key = text.find("marker_height:");
  ASSERT_NE(key, std::string::npos);
  text.erase(key, text.find('\n', key) + 1 - key);
  const CalibrationFile g = load_calibration_file(write("no_marker_height.yaml", text));
  EXPECT_EQ(g.marker_height, 0.405);  // the default robot: a 0.4 m body, the marker 5 mm above it
  EXPECT_EQ(g.marker_height, world::default_marker_height());
  EXPECT_EQ(CalibrationFile{}.marker_height, world::default_marker_height());
}

TEST(CalibrationFile, BadFilesNameTheKey) {
  const std::string good = format_calibration_file(example());
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  expect_error(replaced("method: tsai", "method: zhang"), "method");
  expect_error(replaced("pairs: 200", "pairs: 200\n    colour: red"), "colour");
  expect_error(replaced("type: projected", "type: uniform"), "type");
  expect_error(replaced("fx: ", "fx: -"), "fx");
  expect_error(replaced("- name: east", "- name: west"), "duplicate camera");
  expect_error("cameras: []\n", "cameras");
  expect_error("just a string\n", "calibration");
  // A rotation that is not one.
  std::string s = good;
  const auto at = s.find("        - [") + 11;
  s.replace(at, 1, "9");
  expect_error(s, "rotation");
}

TEST(CalibrationFile, MissingFileIsAnInputError) {
  EXPECT_THROW(load_calibration_file("/nonexistent/calib.yaml"), world::InputError);
}

}  // namespace
}  // namespace cameras
