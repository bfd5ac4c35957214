#pragma once
// The measurement vocabulary shared by every source (simulator, log players),
// the camera pipeline, the localizers and the recorder. Timestamps are seconds
// (double) on one clock per run; DESIGN.md "Time".

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "world/pose2.h"

namespace world {

// Odometry as a pose in the odometry frame: consumers use the motion between
// two consecutive readings (Probabilistic Robotics 5.4), never the absolute value.
struct OdometryReading {
  double stamp = 0.0;
  Pose2 pose;
  std::size_t robot = 0;  // whose wheels
};

struct LaserScan {
  double stamp = 0.0;
  std::vector<float> ranges;     // metres; a reading >= range_max means "no return"
  double angle_min = 0.0;        // radians, beam 0, in the sensor frame
  double angle_increment = 0.0;  // radians between consecutive beams
  double range_min = 0.0;        // metres
  double range_max = 0.0;        // metres
  Pose2 sensor_pose;             // laser in the robot (base) frame
  std::size_t robot = 0;         // whose laser

  double beam_angle(std::size_t i) const { return angle_min + angle_increment * static_cast<double>(i); }
};

struct CameraFrame {
  double stamp = 0.0;
  std::string camera_id;
  cv::Mat image;  // BGR, 8 bits per channel, OpenCV convention (u right, v down)
};

// The robot's marker as a camera's detector found it in one frame (pixels,
// OpenCV convention: u right, v down, origin top-left).
struct MarkerPixel {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // (u, v), sub-pixel
  double size_px = 0.0;     // equivalent diameter; 0 where the detector reports none (an analytic camera)
  double confidence = 0.0;  // detector score in [0, 1]
};

// What a camera made of one frame captured at `stamp`: the marker, or
// nothing found (evidence that the robot was not in view, for negative
// detections). The same whether it came from rendered pixels through the
// detector, an analytic camera or a log's CAMDET / CAMNODET line: nothing
// downstream knows which. It follows its frame (if any) in the stream.
// In a team a camera looks for every robot's marker (each its own colours):
// one observation per robot per frame, `robot` the one it looked for. A
// camera may be fixed or mounted on a robot (the camera pipeline knows which).
struct MarkerObservation {
  double stamp = 0.0;  // capture
  std::string camera_id;
  std::optional<MarkerPixel> marker;
  std::size_t robot = 0;  // whose marker
};

// A camera's belief that the robot is at `position` on the floor: what the
// camera pipeline makes of a marker observation through the camera's model,
// for the localizers (not itself a measurement of the stream).
struct Detection {
  double stamp = 0.0;
  std::string camera_id;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();      // metres, world frame
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  // m^2
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();          // marker centre (u, v)
  std::size_t robot = 0;                                    // whose marker
};

// The reference pose (simulator truth, or a log's corrected pose).
struct GroundTruth {
  double stamp = 0.0;
  Pose2 pose;
  std::size_t robot = 0;  // whose pose
};

// Something that happened in the run (kidnap, camera_off, camera_on, calibrated,
// obstacle_start, ...): recorded in events.csv, ignored by the localizers.
struct Event {
  double stamp = 0.0;
  std::string kind;    // events.csv `kind`
  std::string source;  // events.csv `source`: a camera id, "robot", an obstacle name
  double x = 0.0, y = 0.0;  // metres, where the event has a position (NaN otherwise)
  std::string detail;
};

using Measurement =
    std::variant<OdometryReading, LaserScan, CameraFrame, MarkerObservation, GroundTruth, Event>;

inline double stamp_of(const Measurement& m) {
  return std::visit([](const auto& v) { return v.stamp; }, m);
}

}  // namespace world
