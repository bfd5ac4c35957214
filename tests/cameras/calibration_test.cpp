#include "cameras/calibration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "world/random.h"

namespace {

using cameras::CalibrationError;
using cameras::CalibrationMethod;
using cameras::CalibrationOptions;
using cameras::CalibrationPair;
using cameras::CalibrationResult;
using cameras::CameraIntrinsics;
using cameras::CameraPose;
using cameras::FloorRegion;
using cameras::PinholeCamera;
using testing::HasSubstr;

constexpr double kMarkerHeight = 0.405;  // RobotAppearance's default, metres

CameraIntrinsics lens(double k1, double k2 = 0.0) {
  CameraIntrinsics k = CameraIntrinsics::from_hfov(480, 360, M_PI / 2.0);  // f = 240 px
  k.k1 = k1;
  k.k2 = k2;
  return k;
}

// Taller than wide, so Tsai's solve runs in the camera's own frame (the
// others run in the frame turned a quarter: their farthest pixel is in x).
CameraIntrinsics portrait(double k1) {
  CameraIntrinsics k = CameraIntrinsics::from_hfov(360, 480, 70.0 * M_PI / 180.0);
  k.k1 = k1;
  return k;
}

struct NamedCamera {
  std::string name;
  PinholeCamera camera;
};

// The office's kinds of mount. "origin on axis" looks at the world origin on
// the marker plane: in world coordinates Tx = Ty = 0, Tsai's ill-conditioned case.
std::vector<NamedCamera> cameras_with(double k1) {
  return {{"wall", {lens(k1), CameraPose::look_at({4.0, 4.3, 2.4}, {4.0, 5.8, 0.0})}},
          {"origin on axis", {lens(k1), CameraPose::look_at({-2.5, -1.5, 2.4}, {0.0, 0.0, kMarkerHeight})}},
          {"corridor east end", {lens(k1), CameraPose::look_at({19.7, 5.6, 2.3}, {13.0, 5.0, 0.0})}},
          {"portrait", {portrait(k1), CameraPose::look_at({1.0, 2.0, 2.2}, {3.0, 3.0, 0.0})}}};
}

PinholeCamera ceiling_camera(double k1) { return {lens(k1), CameraPose::look_at({10.0, 9.0, 2.45}, {10.0, 9.0, 0.0})}; }

// Uniform points on the marker plane within 10 m of the camera whose pixels
// fall in the image, pixels plus N(0, sigma^2) noise per axis. The noise is
// drawn whatever sigma, so one seed gives the same points and noise directions
// at every sigma.
std::vector<CalibrationPair> sample_pairs(const PinholeCamera& camera, double sigma, std::uint64_t seed,
                                          std::size_t count = 200) {
  std::mt19937_64 rng(seed);
  std::vector<CalibrationPair> pairs;
  while (pairs.size() < count) {
    const Eigen::Vector3d p(camera.pose().position.x() + 20.0 * (world::uniform01(rng) - 0.5),
                            camera.pose().position.y() + 20.0 * (world::uniform01(rng) - 0.5), kMarkerHeight);
    const auto px = camera.project(p);
    if (!px || !camera.in_image(*px)) continue;
    const double du = world::standard_normal(rng), dv = world::standard_normal(rng);
    pairs.push_back({p, *px + sigma * Eigen::Vector2d(du, dv)});
  }
  return pairs;
}

FloorRegion square_around(const PinholeCamera& camera, double half) {
  const Eigen::Vector2d c = camera.pose().position.head<2>();
  return {{{c + Eigen::Vector2d(-half, -half), c + Eigen::Vector2d(half, -half), c + Eigen::Vector2d(half, half),
            c + Eigen::Vector2d(-half, half)}},
          {}};
}

CalibrationResult calibrate(CalibrationMethod method, const std::vector<CalibrationPair>& pairs,
                            const PinholeCamera& truth, const CalibrationOptions& options = {}) {
  return cameras::calibrate(method, pairs, truth.intrinsics().width, truth.intrinsics().height, options);
}

struct Errors {
  double f_rel, k1, position_m, rotation_rad, floor_m, rms_px;
};

Errors errors(const CalibrationResult& r, const PinholeCamera& truth) {
  const auto &k = r.camera.intrinsics(), &t = truth.intrinsics();
  const Eigen::Matrix3d d = truth.pose().world_from_camera.transpose() * r.camera.pose().world_from_camera;
  return {std::max(std::abs(k.fx / t.fx - 1.0), std::abs(k.fy / t.fy - 1.0)),
          std::abs(k.k1 - t.k1),
          (r.camera.pose().position - truth.pose().position).norm(),
          Eigen::AngleAxisd(d).angle(),
          cameras::floor_rms_m(r.camera, truth, square_around(truth, 10.0), kMarkerHeight),
          r.reprojection_rms_px};
}

Errors report(const std::string& what, const CalibrationResult& r, const PinholeCamera& truth) {
  const Errors e = errors(r, truth);
  std::printf("[ figures  ] %-40s f %.1e rel, k1 %.1e, position %.1e m, rotation %.1e rad, floor %.1e m, rms %.3g px\n",
              what.c_str(), e.f_rel, e.k1, e.position_m, e.rotation_rad, e.floor_m, e.rms_px);
  return e;
}

void expect_recovered(const Errors& e, double tolerance) {
  EXPECT_LT(e.f_rel, tolerance);
  EXPECT_LT(e.k1, tolerance);
  EXPECT_LT(e.position_m, tolerance);
  EXPECT_LT(e.rotation_rad, tolerance);
}

const std::vector<CalibrationMethod> kAllMethods = {CalibrationMethod::kTsai, CalibrationMethod::kOpenCv,
                                                    CalibrationMethod::kHomography};

void expect_error(const std::vector<CalibrationPair>& pairs, const std::string& message,
                  const std::vector<CalibrationMethod>& methods = kAllMethods) {
  for (CalibrationMethod method : methods) {
    try {
      cameras::calibrate(method, pairs, 480, 360);
      ADD_FAILURE() << cameras::method_name(method) << " accepted pairs that should give: " << message;
    } catch (const CalibrationError& e) {
      EXPECT_THAT(e.what(), HasSubstr(message)) << cameras::method_name(method);
    }
  }
}

TEST(CalibrationMethods, NamesRoundTrip) {
  for (CalibrationMethod m : kAllMethods) EXPECT_EQ(cameras::parse_method(cameras::method_name(m)), m);
  EXPECT_EQ(cameras::method_name(CalibrationMethod::kOpenCv), "opencv");
  EXPECT_FALSE(cameras::parse_method("zhang"));
}

TEST(CalibrationFloorRms, ShiftAlongThePlaneIsTheShift) {
  const PinholeCamera truth = cameras_with(-0.05)[0].camera;
  CameraPose moved = truth.pose();
  moved.position.x() += 0.1;  // every back-projected point moves by 0.1 m along x
  EXPECT_NEAR(cameras::floor_rms_m(truth, truth, square_around(truth, 10.0), kMarkerHeight), 0.0, 1e-9);
  EXPECT_NEAR(cameras::floor_rms_m({truth.intrinsics(), moved}, truth, square_around(truth, 10.0), kMarkerHeight), 0.1,
              1e-9);
}

// Exact pairs: every stage is exact in exact arithmetic (radial alignment is
// unaffected by radial distortion), so what is left is rounding and LM's stop.
TEST(CalibrationTsai, RecoversExactCameras) {
  for (const auto& [name, truth] : cameras_with(-0.05)) {
    SCOPED_TRACE(name);
    const CalibrationResult r = calibrate(CalibrationMethod::kTsai, sample_pairs(truth, 0.0, 1), truth);
    const Errors e = report("tsai exact, " + name, r, truth);
    expect_recovered(e, 1e-6);
    EXPECT_LT(e.rms_px, 1e-6);
    EXPECT_EQ(r.pairs, 200u);
  }
}

// The office's strongest lens (k1 -0.18, k2 0.03), k2 estimated.
TEST(CalibrationTsai, RecoversExactK2WhenAsked) {
  const PinholeCamera truth(lens(-0.18, 0.03), CameraPose::look_at({4.0, 4.3, 2.4}, {4.0, 5.8, 0.0}));
  CalibrationOptions with_k2;
  with_k2.estimate_k2 = true;
  const auto pairs = sample_pairs(truth, 0.0, 9);
  for (CalibrationMethod method : {CalibrationMethod::kTsai, CalibrationMethod::kOpenCv}) {
    const CalibrationResult r = calibrate(method, pairs, truth, with_k2);
    report(cameras::method_name(method) + " exact, k1 -0.18, k2 0.03", r, truth);
    EXPECT_NEAR(r.camera.intrinsics().k2, 0.03, method == CalibrationMethod::kTsai ? 1e-6 : 1e-5);
  }
}

// OpenCV takes float points (calibrateCamera and findHomography convert to
// CV_32F, ~6e-8 relative): pixels near 400 carry ~2e-5 px of rounding, plane
// coordinates ~3e-7 m. Measured: ~1e-7 in f, k1 and the pose; allow 100 times.
TEST(CalibrationOpenCv, RecoversExactCamerasToFloatPrecision) {
  for (const auto& [name, truth] : cameras_with(-0.05)) {
    SCOPED_TRACE(name);
    const CalibrationResult r = calibrate(CalibrationMethod::kOpenCv, sample_pairs(truth, 0.0, 1), truth);
    const Errors e = report("opencv exact, " + name, r, truth);
    expect_recovered(e, 1e-5);
    EXPECT_LT(e.rms_px, 1e-4);
  }
}

// A ceiling camera tilted 6 deg (just above min_tilt_rad) with k1 -0.05: the
// distortion leaves the homography without a real focal length, so
// calibrateCamera starts from a nominal lens and still converges.
TEST(CalibrationOpenCv, SlightTiltWithDistortionConverges) {
  const PinholeCamera truth(
      lens(-0.05), CameraPose::look_at({10.0, 9.0, 2.45}, {10.0, 9.0 + 2.45 * std::tan(6.0 * M_PI / 180.0), 0.0}));
  const auto pairs = sample_pairs(truth, 0.0, 10);
  EXPECT_THROW(cameras::calibrate_homography(pairs, 480, 360), CalibrationError);
  expect_recovered(report("tsai exact, ceiling tilted 6 deg", calibrate(CalibrationMethod::kTsai, pairs, truth), truth),
                   1e-6);
  expect_recovered(
      report("opencv exact, ceiling tilted 6 deg", calibrate(CalibrationMethod::kOpenCv, pairs, truth), truth), 1e-5);
}

TEST(CalibrationHomography, ExactWithoutDistortionToFloatPrecision) {
  for (const auto& [name, truth] : cameras_with(0.0)) {
    SCOPED_TRACE(name);
    const CalibrationResult r = calibrate(CalibrationMethod::kHomography, sample_pairs(truth, 0.0, 1), truth);
    const Errors e = report("homography exact k1 = 0, " + name, r, truth);
    expect_recovered(e, 1e-5);
    EXPECT_LT(e.rms_px, 1e-4);
    EXPECT_EQ(r.camera.intrinsics().k1, 0.0);
  }
}

TEST(CalibrationTsai, BeatsTheHomographyWithDistortion) {
  const PinholeCamera truth = cameras_with(-0.05)[0].camera;
  const auto pairs = sample_pairs(truth, 0.3, 2);
  const Errors tsai = report("tsai, k1 -0.05, 0.3 px", cameras::calibrate_tsai(pairs, 480, 360), truth);
  const Errors h = report("homography, k1 -0.05, 0.3 px", cameras::calibrate_homography(pairs, 480, 360), truth);
  // The homography folds the distortion into f and the pose: several pixels.
  EXPECT_GT(h.rms_px, 3.0 * tsai.rms_px);
  EXPECT_GT(h.floor_m, 3.0 * tsai.floor_m);
}

// Residual RMS of a least-squares fit of p parameters to 2N values with
// N(0, sigma^2) noise: sigma sqrt(1 - p / 2N) per axis, here p = 8 (3
// rotation, 3 translation, f, k1), 2N = 400: 0.990 sigma; the reported figure
// is the RMS pixel distance, sqrt(2) times that: 1.400 sigma. The sample RMS
// of 400 values scatters by ~1 / sqrt(800) = 3.5 % (allow 12 %). The same seed
// at sigma 0.3 and 1.0 scales the same noise, so to first order every error
// scales by 10/3.
TEST(CalibrationNoise, RmsNearSigmaAndErrorsGrowWithIt) {
  const PinholeCamera truth = cameras_with(-0.05)[0].camera;
  for (CalibrationMethod method : {CalibrationMethod::kTsai, CalibrationMethod::kOpenCv}) {
    SCOPED_TRACE(cameras::method_name(method));
    const double expected = std::sqrt(2.0 * (1.0 - 8.0 / 400.0));
    std::vector<Errors> at;
    for (double sigma : {0.3, 1.0}) {
      char what[64];
      std::snprintf(what, sizeof what, "%s, noise %.1f px", cameras::method_name(method).c_str(), sigma);
      at.push_back(report(what, cameras::calibrate(method, sample_pairs(truth, sigma, 3), 480, 360), truth));
      EXPECT_NEAR(at.back().rms_px / sigma / expected, 1.0, 0.12);
    }
    // 0.3 px is ~5 mm on the floor 3-5 m away at this slant; 200 pairs over 8
    // parameters average it down by sqrt(200 / 8) = 5: ~1 mm.
    EXPECT_LT(at[0].floor_m, 0.002);
    EXPECT_LT(at[0].position_m, 0.005);
    EXPECT_NEAR(at[1].floor_m / at[0].floor_m, 10.0 / 3.0, 0.4);
    EXPECT_NEAR(at[1].f_rel / at[0].f_rel, 10.0 / 3.0, 0.4);
  }
}

TEST(CalibrationTsai, StagesReportedAndNeverWorse) {
  const PinholeCamera truth = cameras_with(-0.05)[0].camera;
  const CalibrationResult r = cameras::calibrate_tsai(sample_pairs(truth, 0.3, 4), 480, 360);
  ASSERT_EQ(r.stages.size(), 4u);
  const char* names[] = {"radial alignment", "f, Tz", "f, Tz, k1", "all"};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(r.stages[i].name, names[i]);
    std::printf("[ figures  ] tsai stage %-18s %.3f px\n", r.stages[i].name.c_str(), r.stages[i].reprojection_rms_px);
  }
  // Stages 2 and 3 keep radial alignment's rotation, Tx and Ty, so its figure
  // (distance from the radial lines) bounds them from below; each nonlinear
  // stage starts where the previous one ended and LM only takes steps that help.
  EXPECT_LE(r.stages[0].reprojection_rms_px, r.stages[2].reprojection_rms_px);
  EXPECT_GE(r.stages[1].reprojection_rms_px, r.stages[2].reprojection_rms_px);
  EXPECT_GE(r.stages[2].reprojection_rms_px, r.stages[3].reprojection_rms_px);
  EXPECT_NEAR(r.stages[3].reprojection_rms_px, r.reprojection_rms_px, 1e-9);
}

// Looking straight down at the plane, pixel = f / Z x (1 + k1 (r / Z)^2):
// only f / Z and f k1 / Z^3 are observable, so one plane cannot give f.
// The homography is tested without distortion: radial distortion passes for
// a 10 deg tilt in a homography, and it has no k1 to tell them apart.
TEST(CalibrationTsai, CeilingCameraNeedsTheFocalLength) {
  const auto pairs = sample_pairs(ceiling_camera(-0.05), 0.0, 5);
  expect_error(pairs, "nearly parallel to the image", {CalibrationMethod::kTsai, CalibrationMethod::kOpenCv});
  expect_error(sample_pairs(ceiling_camera(0.0), 0.0, 5), "nearly parallel to the image",
               {CalibrationMethod::kHomography});
  const PinholeCamera truth = ceiling_camera(-0.05);
  CalibrationOptions known_f;
  known_f.fixed_focal_px = truth.intrinsics().fx;
  const Errors tsai = report("tsai exact, ceiling, f given", cameras::calibrate_tsai(pairs, 480, 360, known_f), truth);
  expect_recovered(tsai, 1e-6);
  const Errors cv =
      report("opencv exact, ceiling, f given", cameras::calibrate_opencv(pairs, 480, 360, known_f), truth);
  expect_recovered(cv, 1e-5);
  const PinholeCamera no_distortion = ceiling_camera(0.0);
  known_f.fixed_focal_px = no_distortion.intrinsics().fx;
  const CalibrationResult h = cameras::calibrate_homography(sample_pairs(no_distortion, 0.0, 5), 480, 360, known_f);
  expect_recovered(report("homography exact k1 = 0, ceiling, f given", h, no_distortion), 1e-5);
}

TEST(CalibrationChecks, DegenerateInputsSayWhatIsWrong) {
  const PinholeCamera truth = cameras_with(-0.05)[0].camera;
  expect_error({}, "no pairs: the camera never saw the robot");
  expect_error(sample_pairs(truth, 0.0, 6, 12), "12 pairs; at least 20 needed");
  std::vector<CalibrationPair> line, tilted;
  for (int i = 0; i < 40; ++i) {
    // Along x at y = 5.8 +- 0.005: 0.01 m across the line.
    const Eigen::Vector3d p(2.0 + 0.1 * i, 5.8 + (i % 2 ? 0.005 : -0.005), kMarkerHeight);
    line.push_back({p, *truth.project(p)});
  }
  expect_error(line, "the pairs lie on a line: 3.9 m along it, 0.0107 m across it; at least 0.078 m across (2% of the length)");
  for (CalibrationPair p : sample_pairs(truth, 0.0, 7)) {
    p.world.z() += 0.05 * p.world.x() / 10.0;  // a plane tilted by 0.3 deg: centimetres apart
    tilted.push_back(p);
  }
  expect_error(tilted, "pairs are not coplanar");
}

// A small target seen from close by (all pairs within 0.18 m, as a printed
// board): no line, a camera; its extents are what the check looks at, as a
// share, not in metres.
TEST(CalibrationChecks, SmallTargetFromCloseByIsNotALine) {
  const PinholeCamera truth(lens(-0.05), CameraPose::look_at({0.0, -0.5, kMarkerHeight + 0.5}, {0.0, 0.0, kMarkerHeight}));
  std::vector<CalibrationPair> pairs;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const Eigen::Vector3d p(-0.09 + 0.02 * i, -0.09 + 0.02 * j, kMarkerHeight);
      pairs.push_back({p, *truth.project(p)});
    }
  const CalibrationResult r = calibrate(CalibrationMethod::kTsai, pairs, truth);
  EXPECT_NEAR(r.camera.intrinsics().fx, truth.intrinsics().fx, 1e-6 * truth.intrinsics().fx);
  EXPECT_LT(r.reprojection_rms_px, 1e-6);
}

// A camera below the marker plane looking up sees a consistent image, but not
// of a marker on top of the robot: the calibration refuses that solution
// unless told the camera may be on either side.
TEST(CalibrationChecks, CameraBelowThePlaneIsRefused) {
  const PinholeCamera below(lens(0.0), CameraPose::look_at({4.0, 4.3, -1.6}, {4.0, 5.8, kMarkerHeight}));
  expect_error(sample_pairs(below, 0.0, 8), "below the marker plane");
  // Anyone's pairs (a target in its own frame) may have it on either side.
  CalibrationOptions either_side;
  either_side.camera_above_plane = false;
  for (CalibrationMethod method : {CalibrationMethod::kTsai, CalibrationMethod::kOpenCv}) {
    const CalibrationResult r = calibrate(method, sample_pairs(below, 0.0, 8), below, either_side);
    EXPECT_NEAR(r.camera.pose().position.z(), -1.6, 1e-5) << cameras::method_name(method);
    EXPECT_NEAR(r.camera.intrinsics().fx, below.intrinsics().fx, 1e-5 * below.intrinsics().fx);
  }
}

// Gross errors in the world points (the robot's estimate 12 m off for a
// while) are dropped before calibrating; good pairs, with the lens's
// distortion the homography cannot model, are kept.
TEST(CalibrationOutliers, GrossErrorsAreDroppedAndDistortedGoodPairsKept) {
  const PinholeCamera truth = cameras_with(-0.05)[0].camera;
  std::vector<CalibrationPair> pairs = sample_pairs(truth, 0.3, 11);
  std::size_t dropped = 99;
  const CalibrationResult clean =
      cameras::calibrate_robust(CalibrationMethod::kTsai, pairs, 480, 360, {}, 20.0, &dropped);
  EXPECT_EQ(dropped, 0u);  // corner pairs, 20+ px off any homography, come back through the lens model
  for (std::size_t i = 0; i < 30; ++i) pairs[i * 6].world.x() += 12.0;  // the mirror end of the corridor
  // Calibrating with them: refused, or far off (not a usable camera).
  try {
    EXPECT_GT(calibrate(CalibrationMethod::kTsai, pairs, truth).reprojection_rms_px, 5.0);
  } catch (const CalibrationError&) {
  }
  const CalibrationResult r = cameras::calibrate_robust(CalibrationMethod::kTsai, pairs, 480, 360, {}, 20.0, &dropped);
  EXPECT_EQ(dropped, 30u);
  EXPECT_EQ(r.pairs, 170u);
  EXPECT_NEAR(r.reprojection_rms_px, clean.reprojection_rms_px, 0.05);  // as on the clean pairs
  EXPECT_NEAR(r.camera.intrinsics().fx, truth.intrinsics().fx, 0.01 * truth.intrinsics().fx);
}

}  // namespace
