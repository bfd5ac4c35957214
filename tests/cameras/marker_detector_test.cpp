#include "cameras/marker_detector.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <memory>

#include "cameras/scene_renderer.h"
#include "cameras/training.h"
#include "rig.h"
#include "world/input_error.h"

namespace {

using namespace cameras;

class MarkerDetectorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    renderer_ = std::make_unique<SceneRenderer>(rig::office());
    frames_ = std::make_unique<std::vector<LabelledFrame>>(
        render_training_frames(*renderer_, rig::office(), rig::office_cameras(), 6, /*seed=*/11));
    detector_ = std::make_unique<MarkerDetector>(MarkerDetector::train(*frames_));
  }
  static void TearDownTestSuite() {
    detector_.reset();
    frames_.reset();
    renderer_.reset();
  }
  // The corridor camera with the robot 3 m ahead, heading across the view.
  static PinholeCamera corridor() { return rig::office_cameras()[0]; }
  static DynamicScene robot_at(double x, double y, double theta) {
    DynamicScene s;
    s.robot = world::Pose2(x, y, theta);
    return s;
  }
  static std::unique_ptr<SceneRenderer> renderer_;
  static std::unique_ptr<std::vector<LabelledFrame>> frames_;
  static std::unique_ptr<MarkerDetector> detector_;
};
std::unique_ptr<SceneRenderer> MarkerDetectorTest::renderer_;
std::unique_ptr<std::vector<LabelledFrame>> MarkerDetectorTest::frames_;
std::unique_ptr<MarkerDetector> MarkerDetectorTest::detector_;

TEST_F(MarkerDetectorTest, FindsTheMarkerCentreAndSize) {
  const PinholeCamera cam = corridor();
  const DynamicScene scene = robot_at(3.3, 5.2, 1.2);
  const auto d = detector_->detect(renderer_->render(cam, scene));
  ASSERT_TRUE(d);
  const Eigen::Vector2d truth = *cam.project(marker_centre(renderer_->params().robot, *scene.robot));
  EXPECT_LT((d->centre - truth).norm(), 0.6);
  // Equivalent diameter against the true mask's pixel count.
  const double area = cv::countNonZero(renderer_->render_marker_mask(cam, scene));
  EXPECT_NEAR(d->size_px, 2.0 * std::sqrt(area / M_PI), 0.1 * d->size_px);
  EXPECT_GT(d->confidence, 0.5);
  EXPECT_LE(d->confidence, 1.0);
}

TEST_F(MarkerDetectorTest, ClassifiesTheMarkersTwoColours) {
  const cv::Mat labels = detector_->classify(renderer_->render(corridor(), robot_at(3.3, 5.2, 0.0)));
  const cv::Mat truth = renderer_->render_marker_mask(corridor(), robot_at(3.3, 5.2, 0.0));
  const int front = cv::countNonZero(truth == 1), back = cv::countNonZero(truth == 2);
  ASSERT_GT(front, 50);
  // Nearly every true pixel gets its class (blended edge pixels may not).
  EXPECT_GT(cv::countNonZero((labels == 1) & (truth == 1)), 0.85 * front);
  EXPECT_GT(cv::countNonZero((labels == 2) & (truth == 2)), 0.85 * back);
}

TEST_F(MarkerDetectorTest, SeesNothingWithoutTheRobot) {
  for (const PinholeCamera& cam : rig::office_cameras()) EXPECT_FALSE(detector_->detect(renderer_->render(cam, {})));
}

TEST_F(MarkerDetectorTest, RejectsAOneColouredObject) {
  DynamicScene scene;
  MovingObstacle magenta;
  magenta.pose = world::Pose2(3.3, 5.2, 0.0);
  magenta.color = renderer_->params().robot.marker.front_color;
  magenta.radius = 0.15;
  magenta.height = 0.4;
  scene.obstacles.push_back(magenta);
  EXPECT_FALSE(detector_->detect(renderer_->render(corridor(), scene)));
}

TEST_F(MarkerDetectorTest, TrainingIsDeterministic) {
  const MarkerDetector again = MarkerDetector::train(*frames_);
  const cv::Mat frame = renderer_->render(corridor(), robot_at(4.0, 5.0, 2.0));
  EXPECT_EQ(cv::norm(detector_->classify(frame), again.classify(frame), cv::NORM_INF), 0.0);
}

TEST_F(MarkerDetectorTest, NoMarkerPixelsTrainsADetectorThatSeesNothing) {
  std::vector<LabelledFrame> empty{{renderer_->render(corridor(), {}), cv::Mat::zeros(480, 640, CV_8U)}};
  const MarkerDetector blind = MarkerDetector::train(empty);
  EXPECT_FALSE(blind.detect(renderer_->render(corridor(), robot_at(3.3, 5.2, 1.2))));
}

TEST_F(MarkerDetectorTest, SaveAndLoadRoundTrip) {
  const std::string path = ::testing::TempDir() + "marker_detector.yml";
  detector_->save(path);
  const MarkerDetector loaded = MarkerDetector::load(path);
  const cv::Mat frame = renderer_->render(corridor(), robot_at(3.3, 5.2, 1.2));
  EXPECT_EQ(cv::norm(detector_->classify(frame), loaded.classify(frame), cv::NORM_INF), 0.0);
  EXPECT_EQ(loaded.params().min_area_px, detector_->params().min_area_px);
  std::remove(path.c_str());
}

TEST_F(MarkerDetectorTest, LoadRejectsMissingAndForeignFiles) {
  EXPECT_THROW(MarkerDetector::load("/nonexistent/detector.yml"), world::InputError);
  const std::string path = ::testing::TempDir() + "not_a_detector.yml";
  std::ofstream(path) << "%YAML:1.0\n---\nformat: something_else\n";
  try {
    MarkerDetector::load(path);
    ADD_FAILURE() << "expected InputError";
  } catch (const world::InputError& e) {
    EXPECT_EQ(e.key(), "format");
  }
  std::remove(path.c_str());
}

}  // namespace
