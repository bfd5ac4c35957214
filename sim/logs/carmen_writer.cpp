#include "sim/logs/carmen_writer.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace sim {
namespace {

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string pose(const world::Pose2& p) { return num(p.x) + " " + num(p.y) + " " + num(p.theta); }

// "ts host logger_ts": the host field is ours.
std::string stamp(double t) { return num(t) + " dsmcl " + num(t); }

}  // namespace

CarmenLogWriter::CarmenLogWriter(std::ostream& out) : out_(out) {
  out_ << "# CARMEN log written by dsmcl (sim/logs/carmen_writer.h)\n";
}

void CarmenLogWriter::write(const world::Measurement& m) {
  if (const auto* od = std::get_if<world::OdometryReading>(&m)) {
    odometry_ = od->pose;
    out_ << "ODOM " << pose(od->pose) << " 0 0 0 " << stamp(od->stamp) << "\n";
  } else if (const auto* gt = std::get_if<world::GroundTruth>(&m)) {
    out_ << "TRUEPOS " << pose(gt->pose) << " " << pose(odometry_) << " " << stamp(gt->stamp) << "\n";
  } else if (const auto* o = std::get_if<world::MarkerObservation>(&m)) {
    write_detection(to_pixel_detection(*o));
  } else if (const auto* s = std::get_if<world::LaserScan>(&m)) {
    const double fov = s->angle_increment * static_cast<double>(s->ranges.size() > 0 ? s->ranges.size() - 1 : 0);
    out_ << "ROBOTLASER1 0 " << num(s->angle_min) << " " << num(fov) << " " << num(s->angle_increment) << " "
         << num(s->range_max) << " 0.01 0 " << s->ranges.size();
    for (float r : s->ranges) out_ << " " << num(r);
    out_ << " 0 " << pose(odometry_.compose(s->sensor_pose)) << " " << pose(odometry_) << " 0 0 0 0 0 "
         << stamp(s->stamp) << "\n";
  }
}

void CarmenLogWriter::write_detection(const PixelDetection& d) { out_ << format_pixel_detection(d) << "\n"; }

}  // namespace sim
