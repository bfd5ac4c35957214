// TeamExchangeGate: the pair's first detection is integrated; while the two
// stand still no other is; once each has moved (or turned) enough the next
// one is. And the reason for it, in the filter: 600 detections of a robot
// standing still (10 Hz for 60 s) through the gate leave its belief as one
// detection leaves it, where without the gate it collapses far below what
// the detection supports.

#include "localization/policies/team_exchange.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "localization/mcl.h"
#include "localization/sensor/robot_detection.h"
#include "small_world.h"

namespace localization {
namespace {

TEST(TeamExchangeGate, OnlyTheFirstOfAPairStandingStill) {
  TeamExchangeGate gate;
  gate.track("a", {1, 1, 0});
  gate.track("b", {5, 1, M_PI});
  EXPECT_TRUE(gate.admit("a", "b"));
  int admitted = 0;
  for (int k = 0; k < 599; ++k) {
    gate.track("a", {1, 1, 0});
    gate.track("b", {5, 1, M_PI});
    admitted += gate.admit(k % 2 ? "a" : "b", k % 2 ? "b" : "a");  // either robot seeing the other
  }
  EXPECT_EQ(admitted, 0);
}

TEST(TeamExchangeGate, AgainOnceEachOfTheTwoHasMovedOrTurned) {
  TeamExchangeParams p;
  p.min_travel_m = 0.5;
  p.min_turn_rad = 0.5;
  TeamExchangeGate gate(p);
  gate.track("a", {0, 0, 0});
  gate.track("b", {4, 0, 0});
  ASSERT_TRUE(gate.admit("a", "b"));
  gate.track("a", {0.6, 0, 0});  // a moved, b did not
  EXPECT_FALSE(gate.admit("a", "b"));
  gate.track("b", {4, 0, 0.6});  // b turned
  EXPECT_TRUE(gate.admit("b", "a"));
  // Travel is summed: 0.3 m out and 0.3 m back is 0.6 m.
  gate.track("a", {0.9, 0, 0});
  gate.track("a", {0.6, 0, 0});
  gate.track("b", {4, 0, 0});
  EXPECT_TRUE(gate.admit("a", "b"));
  EXPECT_NEAR(gate.travelled("a").first, 1.2, 1e-12);
  EXPECT_NEAR(gate.travelled("b").second, 1.2, 1e-12);
  // Another pair has its own first exchange.
  EXPECT_TRUE(gate.admit("a", "c"));
  EXPECT_THROW(TeamExchangeGate(TeamExchangeParams{-1.0, 0.5}), std::invalid_argument);
}

// The detected robot's belief: 2,000 particles, 1 m sd around (5, 5); the
// detector knows it stands at (3, 5) facing +x and sees the other 2 m ahead
// with 0.2 m sd. Returns the x variance after `frames` detections, through
// the gate or not.
double variance_after(int frames, bool gated) {
  MclConfig c;
  c.min_particles = c.max_particles = 2000;
  Mcl detected(c, localization_test::wall_grid(), 3);
  const Eigen::Vector3d sd(1.0, 1.0, 0.1);
  detected.initialize_gaussian({5, 5, 0}, sd.cwiseProduct(sd).asDiagonal());
  detected.on_odometry({0.0, world::Pose2()});
  RelativeObservation seen;
  seen.position = {2.0, 0.0};
  seen.covariance = Eigen::Matrix2d::Identity() * 0.04;
  const auto density = std::make_shared<const TeamDensity>(
      TeamDensity::of_detected(localization_test::particles_at({{3, 5, 0}}), world::Pose2(), seen, 1.0 / 100.0));
  TeamExchangeGate gate;
  for (int k = 0; k < frames; ++k) {
    gate.track("detector", {3, 5, 0});
    gate.track("detected", {0, 0, 0});
    if (!gated || gate.admit("detector", "detected")) detected.weigh(RobotDetection{0.0, density});
  }
  return detected.estimate().covariance(0, 0);
}

TEST(TeamExchangeGate, KeepsABeliefSeenStandingStillFromCollapsing) {
  const double once = variance_after(1, false);
  // One detection: 1 m prior and 0.2 m detection give about 0.2 m.
  EXPECT_NEAR(std::sqrt(once), 0.2, 0.03);
  EXPECT_NEAR(variance_after(600, true), once, 1e-12);
  // Without the rule the same evidence 600 times: sd 0.2 / sqrt(600) would
  // be 8 mm, and the particles run out long before.
  EXPECT_LT(variance_after(600, false), 0.1 * once);
}

}  // namespace
}  // namespace localization
