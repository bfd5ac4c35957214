// cameras::CalibrationCollector against scripted robot positions: what is
// paired, what waits and in which order it is retried, what is counted as
// unsure and what is dropped; CameraObservations::add's pair on the plane.

#include "cameras/calibration_collector.h"

#include <gtest/gtest.h>

#include <map>

namespace cameras {
namespace {

using Kind = RobotPositions::At::Kind;

// Answers from a table of stamps; a stamp not in it is kUnknown.
class Scripted : public RobotPositions {
 public:
  std::map<double, At> answers;
  At at(double stamp) const override {
    const auto it = answers.find(stamp);
    return it == answers.end() ? At{} : it->second;
  }
  void known(double stamp, Eigen::Vector2d p, std::optional<Eigen::Vector2d> truth = std::nullopt) {
    answers[stamp] = {Kind::kKnown, p, truth};
  }
  void answer(double stamp, Kind kind) { answers[stamp] = {kind, Eigen::Vector2d::Zero(), std::nullopt}; }
};

CalibrationCollectorParams params(std::size_t target = 200, double spacing = 0.0) {
  CalibrationCollectorParams p;
  p.pairs.target_pairs = target;
  p.pairs.min_spacing_m = spacing;
  p.marker_height = 0.5;
  return p;
}

TEST(CalibrationCollector, PairsKnownPositionsCountsUnsureAndDropsUnknown) {
  Scripted at;
  at.known(1.0, {2.0, 3.0}, Eigen::Vector2d(2.1, 3.1));
  at.answer(2.0, Kind::kUnsure);
  CalibrationCollector c({"cam"}, params());
  c.on_pixel("cam", 1.0, {10, 20}, at);
  c.on_pixel("cam", 2.0, {11, 21}, at);
  c.on_pixel("cam", 3.0, {12, 22}, at);    // kUnknown: dropped, not counted as unsure
  c.on_pixel("other", 1.0, {13, 23}, at);  // not one of its cameras
  EXPECT_EQ(c.camera("other"), nullptr);
  const CameraObservations* obs = c.camera("cam");
  ASSERT_NE(obs, nullptr);
  EXPECT_EQ(obs->seen, 3u);
  EXPECT_EQ(obs->unconfident, 1u);
  ASSERT_EQ(obs->detections.size(), 1u);
  EXPECT_EQ(obs->detections[0].reference, Eigen::Vector2d(2.0, 3.0));
  EXPECT_EQ(*obs->detections[0].truth, Eigen::Vector2d(2.1, 3.1));
  ASSERT_EQ(obs->collector.pairs().size(), 1u);
  EXPECT_EQ(obs->collector.pairs()[0].world, Eigen::Vector3d(2.0, 3.0, 0.5));
  EXPECT_EQ(obs->collector.pairs()[0].pixel, Eigen::Vector2d(10, 20));
}

TEST(CalibrationCollector, PixelsNotYetKnownWaitAndAreRetriedInTheOrderTheyCame) {
  Scripted at;
  at.answer(1.0, Kind::kNotYet);
  at.answer(1.5, Kind::kNotYet);
  CalibrationCollector c({"a", "b"}, params());
  c.on_pixel("b", 1.0, {1, 1}, at);
  c.on_pixel("a", 1.5, {2, 2}, at);
  c.retry(at);  // nothing known yet: both keep waiting
  EXPECT_TRUE(c.camera("a")->detections.empty());
  at.known(1.0, {1.0, 0.0});
  c.retry(at);  // b's pixel is paired; a's waits on
  EXPECT_EQ(c.camera("b")->detections.size(), 1u);
  EXPECT_TRUE(c.camera("a")->detections.empty());
  at.known(1.5, {1.5, 0.0});
  c.on_pixel("a", 1.0, {3, 3}, at);  // known at once: paired before the one still waiting
  c.retry(at);
  ASSERT_EQ(c.camera("a")->detections.size(), 2u);
  EXPECT_EQ(c.camera("a")->detections[0].stamp, 1.0);
  EXPECT_EQ(c.camera("a")->detections[1].stamp, 1.5);
}

TEST(CalibrationCollector, FinishDropsWhatStillWaits) {
  Scripted at;
  at.answer(1.0, Kind::kNotYet);
  CalibrationCollector c({"a"}, params());
  c.on_pixel("a", 1.0, {1, 1}, at);
  c.finish();
  at.known(1.0, {1.0, 0.0});
  c.retry(at);
  EXPECT_TRUE(c.camera("a")->detections.empty());
  EXPECT_EQ(c.camera("a")->seen, 1u);
}

TEST(CalibrationCollector, FullAtTheTargetAndAllFullWhenEveryCameraIs) {
  Scripted at;
  CalibrationCollector c({"a", "b"}, params(3, 0.2));
  for (int k = 0; k < 6; ++k) {
    const double t = 0.1 * k;
    at.known(t, {0.1 * k, 0.0});  // 0.1 m apart: every other one kept
    c.on_pixel("a", t, {double(k), 0.0}, at);
  }
  EXPECT_FALSE(c.all_full());
  const CameraObservations* a = c.camera("a");
  EXPECT_EQ(a->detections.size(), 6u);  // every trusted sighting, for the detection model
  ASSERT_EQ(a->collector.pairs().size(), 3u);
  ASSERT_TRUE(a->full_at);
  EXPECT_DOUBLE_EQ(*a->full_at, 0.4);
  for (int k = 0; k < 3; ++k) {
    at.known(1.0 + k, {double(k), 1.0});
    c.on_pixel("b", 1.0 + k, {0.0, double(k)}, at);
  }
  EXPECT_TRUE(c.all_full());
  EXPECT_FALSE(CalibrationCollector({}, params()).all_full());
}

}  // namespace
}  // namespace cameras
