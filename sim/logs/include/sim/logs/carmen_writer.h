#pragma once
// Writes a measurement stream as a CARMEN text log that CarmenLogPlayer
// reads back to the same measurements (README "CARMEN logs"): ODOM for
// odometry, ROBOTLASER1 for scans (it carries its own angles, maximum range
// and the laser's mount), TRUEPOS for reference poses, CAMDET / CAMNODET for
// what the cameras' detectors saw. Numbers with 17 significant digits, so
// the round trip is exact. Used to record a simulated run as a log, so the
// real-log path (replay, calibrate) can be checked against the simulation.

#include <ostream>

#include "sim/logs/camera_detections.h"
#include "world/measurements.h"

namespace sim {

class CarmenLogWriter {
 public:
  explicit CarmenLogWriter(std::ostream& out);
  // Odometry, scans, reference poses and camera observations (CAMDET, or
  // CAMNODET without a marker); other measurements are not written (a
  // frame's pixels: the observation that follows it in the stream is what
  // its detector found).
  void write(const world::Measurement& m);
  void write_detection(const PixelDetection& detection);

 private:
  std::ostream& out_;
  world::Pose2 odometry_;  // the latest odometry pose: CARMEN stores it with scans and reference poses
};

}  // namespace sim
