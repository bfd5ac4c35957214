#pragma once
// One CARMEN log line turned into a record (private to sim/logs): the
// parsing half of the CARMEN player, kept apart from the layout and stamp
// rules in carmen_log.cpp.

#include <string>
#include <vector>

#include "sim/logs/carmen_log.h"

namespace sim::logs_detail {

struct CarmenRecord {
  enum class Kind { kOdometry, kFrontLaser, kRearLaser, kRobotLaser, kTruePose, kCamera };
  Kind kind = Kind::kOdometry;
  int line = 0;        // 1-based
  double stamp = 0.0;  // as written (the ipc timestamp field)
  world::Pose2 pose;       // ODOM pose; FLASER/RLASER x y theta; TRUEPOS true pose; ROBOTLASER1 laser pose
  world::Pose2 odom_pose;  // FLASER/RLASER/TRUEPOS odom_x odom_y odom_theta; ROBOTLASER1 robot pose
  world::LaserScan scan;   // laser records
  PixelDetection detection;  // camera records

  bool is_laser() const {
    return kind == Kind::kFrontLaser || kind == Kind::kRearLaser || kind == Kind::kRobotLaser;
  }
};

struct CarmenParse {
  std::vector<CarmenRecord> records;  // file order
  CarmenLogStats stats;               // line and record counts (layout fields left unset)
  std::vector<std::string> problems;  // skipped lines
};

// Reads every line; PARAM laser offsets are applied to the FLASER/RLASER
// sensor poses wherever the PARAM line is. Throws world::InputError for the
// first corrupt line under CorruptLinePolicy::kFatal.
CarmenParse parse_carmen_text(const std::string& text, const std::string& file, const CarmenLogOptions& options);

// Beam 0's angle and the step between beams (radians) of an n-beam
// FLASER/RLASER under the given convention.
void carmen_beam_angles(int beams, CarmenBeamAngles convention, double* angle_min, double* angle_increment);

}  // namespace sim::logs_detail
