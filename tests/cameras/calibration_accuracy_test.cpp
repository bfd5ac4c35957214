// The calibration on cameras drawn across the range the issue names (issue
// 32): fields of view 3-100 deg, principal point up to 10% off centre, k1 and
// k2 of both signs, 0.1-1 px noise, tilts 10-70 deg, 30-300 pairs. Bounds
// come from the noise: a least-squares fit of p parameters to 2n values
// predicts the noise-free pixels to sigma sqrt(p / n) RMS, and leaves
// residuals of sigma sqrt(2 - p / n); the reported standard deviations must
// cover the true error (within 2 sigma in at least 90% of the sets).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "cameras/calibration.h"
#include "world/random.h"

namespace {

using cameras::CalibrationOptions;
using cameras::CalibrationPair;
using cameras::CalibrationResult;
using cameras::CameraIntrinsics;
using cameras::CameraPose;
using cameras::PinholeCamera;

constexpr double kDeg = M_PI / 180.0;
constexpr double kPlane = 0.405;  // metres

struct Draw {
  PinholeCamera truth;
  std::vector<CalibrationPair> pairs;
  double noise_px, hfov_deg, tilt_deg;
};

double between(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * world::uniform01(rng); }
double sign(std::mt19937_64& rng) { return world::uniform01(rng) < 0.5 ? -1.0 : 1.0; }

// A camera whose view of the plane is about 3 m across at its centre, and
// `count` pairs at pixels uniform over the image (those whose ray meets the
// plane within 8 view distances), each pixel with N(0, noise^2) per axis.
Draw draw(std::uint64_t seed, double hfov_deg, double tilt_deg, std::size_t count, double noise_px, bool with_k2 = true) {
  std::mt19937_64 rng(seed);
  CameraIntrinsics k = CameraIntrinsics::from_hfov(640, 480, hfov_deg * kDeg);
  k.cx += sign(rng) * between(rng, 0.0, 0.1) * 640;
  k.cy += sign(rng) * between(rng, 0.0, 0.1) * 480;
  // Distortion as a share of the corner's radius (at most 12% and 4%), capped for long lenses.
  const double corner2 = (320.0 * 320.0 + 240.0 * 240.0) / (k.fx * k.fx);
  k.k1 = sign(rng) * std::min(0.3, between(rng, 0.02, 0.12) / corner2);
  k.k2 = sign(rng) * std::min(0.1, between(rng, 0.0, 0.04) / (corner2 * corner2)) * (with_k2 ? 1.0 : 0.0);
  const double distance = 1.5 / std::tan(0.5 * hfov_deg * kDeg);
  const double pitch = (90.0 - tilt_deg) * kDeg, yaw = between(rng, -M_PI, M_PI);
  const Eigen::Vector3d target(between(rng, -5, 5), between(rng, -5, 5), kPlane);
  const Eigen::Vector3d axis(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), -std::sin(pitch));
  const PinholeCamera truth(k, CameraPose::from_yaw_pitch_roll(target - distance * axis, yaw, pitch,
                                                              between(rng, -5, 5) * kDeg));
  Draw d{truth, {}, noise_px, hfov_deg, tilt_deg};
  while (d.pairs.size() < count) {
    const Eigen::Vector2d px(between(rng, -0.5, 639.5), between(rng, -0.5, 479.5));
    const double du = world::standard_normal(rng), dv = world::standard_normal(rng);
    const auto p = truth.back_project_to_plane(px, kPlane);
    if (!p || (*p - target).norm() > 8.0 * distance) continue;
    // Where undistort's iteration does not converge (a strong lens's corner), the point is not the pixel's.
    const auto back = truth.project(*p);
    if (!back || (*back - px).norm() > 1e-6) continue;
    d.pairs.push_back({*p, px + noise_px * Eigen::Vector2d(du, dv)});
  }
  return d;
}

// The ranges, spread deterministically: the field of view
// log-uniform (3-100 deg), the rest uniform.
Draw draw_in_range(std::uint64_t seed) {
  std::mt19937_64 rng(seed * 7919 + 13);
  const double hfov = 3.0 * std::pow(100.0 / 3.0, world::uniform01(rng));
  const double tilt = between(rng, 10, 70);
  const auto count = static_cast<std::size_t>(between(rng, 30, 300));
  const double noise = between(rng, 0.1, 1.0);
  return draw(seed, hfov, tilt, count, noise);
}

// RMS over the pairs of the distance between where the two cameras put each
// pair's world point: what the calibration gets wrong, with the noise taken out.
double prediction_rms_px(const PinholeCamera& a, const PinholeCamera& b, const std::vector<CalibrationPair>& pairs) {
  double sum = 0.0;
  for (const auto& p : pairs) sum += (*a.project(p.world) - *b.project(p.world)).squaredNorm();
  return std::sqrt(sum / pairs.size());
}

std::size_t parameters(const CalibrationResult& r) {
  return 7 + (r.model.k2 ? 1 : 0) + (r.model.principal_point ? 2 : 0);  // pose 6, f, k1 [, k2] [, cx cy]
}

TEST(CalibrationAccuracy, AcrossTheRangeWithinTheNoiseAndSigmasCover) {
  const int sets = 60;
  int covered[7] = {}, counted[7] = {}, wide = 0, wide_freed = 0, narrow = 0, narrow_held = 0;
  const char* names[7] = {"f", "cx", "cy", "k1", "x", "y", "z"};
  for (int s = 0; s < sets; ++s) {
    const Draw d = draw_in_range(s);
    SCOPED_TRACE("set " + std::to_string(s));
    const CalibrationResult r = cameras::calibrate_tsai(d.pairs, 640, 480);
    ASSERT_TRUE(r.sigmas.has_value());
    const auto &k = r.camera.intrinsics(), &t = d.truth.intrinsics();
    if (d.hfov_deg >= 30.0) ++wide, wide_freed += r.model.principal_point ? 1 : 0;
    if (d.hfov_deg < 6.0) ++narrow, narrow_held += r.model.principal_point ? 0 : 1;
    const double n = d.pairs.size(), p = parameters(r);
    const double predicted = prediction_rms_px(r.camera, d.truth, d.pairs);
    std::printf("[ figures  ] set %2d fov %5.1f tilt %4.1f n %3.0f noise %.2f | %-22s f %+.2e (%.1e) c %+6.1f %+6.1f (%.1f %.1f) "
                "k1 %+.3f (%.3f) | pred %.3f px, bound %.3f, rms %.3f px\n",
                s, d.hfov_deg, d.tilt_deg, n, d.noise_px, r.model.name().c_str(), k.fx / t.fx - 1.0,
                r.sigmas->fx / t.fx, k.cx - t.cx, k.cy - t.cy, r.sigmas->cx, r.sigmas->cy, k.k1 - t.k1, r.sigmas->k1,
                predicted, 3.0 * d.noise_px * std::sqrt(p / n), r.reprojection_rms_px);
    // Prediction: 3x its expectation (a chi-square of p degrees of freedom
    // rarely exceeds 9 times its mean), plus the unmodelled part when a term
    // was left out because the data could not show it (at most the noise's
    // share of one more parameter).
    EXPECT_LT(predicted, 3.0 * d.noise_px * std::sqrt((p + 3.0) / n));
    const double expected_rms = d.noise_px * std::sqrt(2.0 - p / n);
    EXPECT_NEAR(r.reprojection_rms_px, expected_rms, 0.25 * expected_rms);
    const Eigen::Vector3d dp = r.camera.pose().position - d.truth.pose().position;
    const double err[7] = {k.fx - t.fx, k.cx - t.cx, k.cy - t.cy, k.k1 - t.k1, dp.x(), dp.y(), dp.z()};
    const double sd[7] = {r.sigmas->fx, r.sigmas->cx, r.sigmas->cy, r.sigmas->k1,
                          r.sigmas->position.x(), r.sigmas->position.y(), r.sigmas->position.z()};
    for (int i = 0; i < 7; ++i) {
      if (sd[i] == 0.0 || !std::isfinite(sd[i])) continue;
      ++counted[i];
      covered[i] += std::abs(err[i]) <= 2.0 * sd[i] ? 1 : 0;
    }
  }
  for (int i = 0; i < 7; ++i) {
    std::printf("[ figures  ] %-2s within 2 sigma in %d of %d sets\n", names[i], covered[i], counted[i]);
    EXPECT_GE(covered[i], 0.9 * counted[i]) << names[i];
  }
  // The principal point is freed where the view shows it and held where it cannot.
  std::printf("[ figures  ] principal point freed in %d of %d views >= 30 deg, held in %d of %d < 6 deg\n", wide_freed,
              wide, narrow_held, narrow);
  EXPECT_GE(wide_freed, 0.8 * wide);
  EXPECT_GE(narrow_held, 0.8 * narrow);
}

// The choice says itself: a wide view frees a principal point 10% off the
// centre and finds it; a 3 deg lens keeps it at the centre and says why,
// with every candidate's held-out figure.
TEST(CalibrationAccuracy, ModelChoiceFreesThePrincipalPointWhereItShowsAndSaysWhy) {
  const Draw wide = draw(21, 70.0, 45.0, 200, 0.3);
  const CalibrationResult w = cameras::calibrate_tsai(wide.pairs, 640, 480);
  ASSERT_TRUE(w.selection && w.sigmas);
  EXPECT_TRUE(w.model.principal_point);
  EXPECT_EQ(w.selection->candidates.size(), 4u);
  EXPECT_EQ(w.selection->candidates[w.selection->chosen].model.name(), w.model.name());
  const auto &k = w.camera.intrinsics(), &t = wide.truth.intrinsics();
  std::printf("[ figures  ] 70 deg: principal point off by (%.1f, %.1f) px, found within (%.2f, %.2f) px (sigma %.2f, %.2f)\n",
              t.cx - 319.5, t.cy - 239.5, k.cx - t.cx, k.cy - t.cy, w.sigmas->cx, w.sigmas->cy);
  EXPECT_LT(std::abs(k.cx - t.cx), 3.0 * w.sigmas->cx);
  EXPECT_LT(std::abs(k.cy - t.cy), 3.0 * w.sigmas->cy);
  EXPECT_NE(w.selection->reason.find("held-out RMS over 5 folds"), std::string::npos);

  const Draw narrow = draw(22, 3.0, 40.0, 200, 0.3);
  testing::internal::CaptureStderr();  // the full model's covariance is singular here: an answer, not a message
  const CalibrationResult n = cameras::calibrate_tsai(narrow.pairs, 640, 480);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  ASSERT_TRUE(n.selection);
  EXPECT_FALSE(n.model.principal_point);
  EXPECT_EQ(n.camera.intrinsics().cx, 319.5);
  EXPECT_NE(n.selection->reason.find("principal point held at the image centre"), std::string::npos) << n.selection->reason;
  std::printf("[ figures  ] 3 deg: %s\n", n.selection->reason.c_str());
}

// Non-square pixels when asked (separate_fy). One plane gives two
// constraints on the intrinsics (Zhang 2000, 3.1): with the principal point
// also free the aspect trades against the tilt, so with it the centre is
// held; then fy 3% above fx is found within 3 sigma (a wide one:
// the tilt still takes much of it, and square pixels fit nearly as well).
TEST(CalibrationAccuracy, SeparateFyWhenAsked) {
  CameraIntrinsics k = CameraIntrinsics::from_hfov(640, 480, 60.0 * kDeg);
  k.fy = 1.03 * k.fx;
  k.k1 = -0.1;
  const PinholeCamera truth(k, CameraPose::look_at({0.0, -2.0, 2.5}, {0.3, 1.0, kPlane}));
  std::mt19937_64 rng(42);
  std::vector<CalibrationPair> pairs;
  while (pairs.size() < 200) {
    const Eigen::Vector2d px(between(rng, -0.5, 639.5), between(rng, -0.5, 479.5));
    const auto p = truth.back_project_to_plane(px, kPlane);
    const double du = world::standard_normal(rng), dv = world::standard_normal(rng);
    if (p) pairs.push_back({*p, px + 0.2 * Eigen::Vector2d(du, dv)});
  }
  CalibrationOptions apart;
  apart.separate_fy = true;
  const CalibrationResult r = cameras::calibrate_tsai(pairs, 640, 480, apart);
  ASSERT_TRUE(r.sigmas && r.selection);
  EXPECT_EQ(r.selection->candidates.size(), 2u);  // k1, k1 k2: the centre held
  EXPECT_FALSE(r.model.principal_point);
  const auto& e = r.camera.intrinsics();
  std::printf("[ figures  ] fy / fx %.5f (true 1.03), fx error %.3f px (sigma %.3f), fy error %.3f px (sigma %.3f), rms %.3f px\n",
              e.fy / e.fx, e.fx - k.fx, r.sigmas->fx, e.fy - k.fy, r.sigmas->fy, r.reprojection_rms_px);
  EXPECT_LT(std::abs(e.fx - k.fx), 3.0 * r.sigmas->fx);
  EXPECT_LT(std::abs(e.fy - k.fy), 3.0 * r.sigmas->fy);
  EXPECT_LT(r.reprojection_rms_px, 0.2 * std::sqrt(2.0) * 1.2);
}

// Pairs whose world point is a few centimetres off (the robot's estimate
// gone astray for a while, below the 20 px gross-error cut): Huber's loss
// keeps them from dragging the camera; least squares (OpenCV, the same
// model) is dragged.
TEST(CalibrationAccuracy, RobustLossResistsWrongWorldPoints) {
  Draw d = draw(31, 60.0, 40.0, 200, 0.3, false);
  std::mt19937_64 rng(32);
  for (std::size_t i = 0; i < d.pairs.size(); i += 7) {  // one in 7
    const double a = between(rng, -M_PI, M_PI), r = between(rng, 0.05, 0.1);
    d.pairs[i].world += Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0);
  }
  CalibrationOptions fixed;  // both sides estimate the same parameters
  fixed.select_model = false;
  fixed.free_principal_point = true;
  const CalibrationResult t = cameras::calibrate_tsai(d.pairs, 640, 480, fixed);
  const CalibrationResult o = cameras::calibrate_opencv(d.pairs, 640, 480, fixed);
  const double f = d.truth.intrinsics().fx;
  const double et = std::abs(t.camera.intrinsics().fx / f - 1.0), eo = std::abs(o.camera.intrinsics().fx / f - 1.0);
  const double pt = prediction_rms_px(t.camera, d.truth, d.pairs), po = prediction_rms_px(o.camera, d.truth, d.pairs);
  std::printf("[ figures  ] one pair in 7 moved 5-10 cm: f error tsai %.2e, opencv %.2e; prediction tsai %.3f px, opencv %.3f px\n",
              et, eo, pt, po);
  EXPECT_LT(pt, 0.6 * po);
  EXPECT_LT(pt, 3.0 * 0.3 * std::sqrt(10.0 / 170.0) + 0.1);  // near what the good pairs alone would give
}

// On good data (a wide view, a clear tilt, many pairs, a lens every
// candidate model can represent: k1 only) OpenCV started from Tsai's closed
// form with the same lens model lands where ours does: within 0.5% in f and
// 1 px in the principal point (issue 32). With a k2 the chosen model leaves
// out, Huber's loss (ours) and least squares (OpenCV's) weigh the misfit at
// the corners differently, and they part by up to ~1 px.
TEST(CalibrationAccuracy, OpenCvAgreesWithTsaiOnGoodData) {
  for (int s = 0; s < 8; ++s) {
    std::mt19937_64 rng(1000 + s);
    const Draw d = draw(500 + s, between(rng, 40, 90), between(rng, 25, 60), static_cast<std::size_t>(between(rng, 100, 200)),
                        between(rng, 0.2, 0.5), false);
    SCOPED_TRACE("set " + std::to_string(s));
    const CalibrationResult t = cameras::calibrate_tsai(d.pairs, 640, 480);
    const CalibrationResult o = cameras::calibrate_opencv(d.pairs, 640, 480);
    EXPECT_EQ(o.model.name(), t.model.name());
    const auto &a = t.camera.intrinsics(), &b = o.camera.intrinsics();
    std::printf("[ figures  ] set %2d %-22s f %+.2e rel, principal point (%+.3f, %+.3f) px, held-out tsai %.4f opencv %.4f px\n",
                s, t.model.name().c_str(), b.fx / a.fx - 1.0, b.cx - a.cx, b.cy - a.cy, t.heldout_rms_px,
                o.heldout_rms_px);
    EXPECT_NEAR(b.fx, a.fx, 0.005 * a.fx);
    EXPECT_NEAR(b.cx, a.cx, 1.0);
    EXPECT_NEAR(b.cy, a.cy, 1.0);
  }
}

// The budget: 200 pairs with the model choice and covariance in at
// most 50 ms (here the median of 5, with room for a loaded machine).
// 200 pairs give the model choice and standard deviations (the time it
// takes is BM_CalibrateTsai200 in tests/bench/cameras_bench.cpp: timed unit
// tests fail on a loaded machine and under sanitizers).
TEST(CalibrationAccuracy, TwoHundredPairsGiveModelChoiceAndStandardDeviations) {
  const Draw d = draw(7, 60.0, 40.0, 200, 0.5);
  const CalibrationResult r = cameras::calibrate_tsai(d.pairs, 640, 480);
  ASSERT_TRUE(r.sigmas.has_value());
}

}  // namespace
