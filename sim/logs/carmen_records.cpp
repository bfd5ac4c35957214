#include "carmen_records.h"

#include <cmath>

#include "text_fields.h"
#include "world/input_error.h"

namespace sim::logs_detail {
namespace {

constexpr double kDegree = M_PI / 180.0;

// Laser offsets from PARAM lines, metres and radians in the robot frame.
struct LaserOffsets {
  double front_x = 0.0, front_y = 0.0, front_theta = 0.0;
  double rear_x = 0.0, rear_y = 0.0, rear_theta = 0.0;
};

world::Pose2 read_pose(const FieldReader& r, std::size_t first, const char* what) {
  const std::string w = what;
  return {r.finite(first, w + " x"), r.finite(first + 1, w + " y"), r.finite(first + 2, w + " theta")};
}

// A reading outside [range_min, range_max) or not a number is "no return":
// stored as range_max (world::LaserScan's convention).
void store_ranges(const FieldReader& r, std::size_t first, int count, world::LaserScan& scan) {
  scan.ranges.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double v = r.number(first + static_cast<std::size_t>(i), "a range (metres)");
    const bool no_return = !(v >= scan.range_min) || !(v < scan.range_max);
    scan.ranges[static_cast<std::size_t>(i)] = static_cast<float>(no_return ? scan.range_max : v);
  }
}

// FLASER / RLASER num_readings r1..rn x y theta odom_x odom_y odom_theta ts [host logger_ts]
CarmenRecord read_flaser(const FieldReader& r, const CarmenLogOptions& o) {
  CarmenRecord rec;
  const int n = r.count(1, "num_readings");
  const std::size_t un = static_cast<std::size_t>(n);
  r.expect_count_between(un + 9, un + 11,
                         "<num_readings> <ranges...> x y theta odom_x odom_y odom_theta timestamp [host logger_ts]");
  rec.scan.range_min = o.range_min;
  rec.scan.range_max = o.range_max;
  carmen_beam_angles(n, o.beam_angles, &rec.scan.angle_min, &rec.scan.angle_increment);
  store_ranges(r, 2, n, rec.scan);
  rec.pose = read_pose(r, un + 2, "pose");
  rec.odom_pose = read_pose(r, un + 5, "odom pose");
  rec.stamp = r.finite(un + 8, "timestamp");
  return rec;
}

// ROBOTLASER1 laser_type start_angle fov angular_res max_range accuracy remission_mode
//   n r1..rn n_remissions rem... laser_x laser_y laser_theta robot_x robot_y robot_theta
//   tv rv forward_safety_dist side_safety_dist turn_axis ts [host logger_ts]
CarmenRecord read_robotlaser(const FieldReader& r, const CarmenLogOptions& o) {
  CarmenRecord rec;
  rec.kind = CarmenRecord::Kind::kRobotLaser;
  const int n = r.count(8, "num_readings");
  const int remissions = r.count(9 + static_cast<std::size_t>(n), "num_remissions");
  const std::size_t base = 10 + static_cast<std::size_t>(n) + static_cast<std::size_t>(remissions);
  r.expect_count_between(base + 12, base + 14, "ROBOTLASER1 with its readings, remissions, poses and timestamp");
  rec.scan.angle_min = r.finite(2, "start_angle (radians)");
  rec.scan.angle_increment = r.finite(4, "angular_resolution (radians)");
  const double max_range = r.finite(5, "maximum_range (metres)");
  rec.scan.range_min = o.range_min;
  rec.scan.range_max = max_range > o.range_min ? max_range : o.range_max;
  store_ranges(r, 9, n, rec.scan);
  rec.pose = read_pose(r, base, "laser pose");
  rec.odom_pose = read_pose(r, base + 3, "robot pose");
  // The laser in the robot frame, from the two poses the record carries,
  // to the nanometre and nanoradian: the subtraction leaves rounding noise
  // of 1e-16 on a mount that is the same in every record (0.1 m comes back as
  // 0.09999999999999987), which a replay of a recorded run would otherwise
  // carry into every beam.
  const auto snap = [](double v) { return std::round(v * 1e9) / 1e9; };
  const world::Pose2 mount = rec.odom_pose.between(rec.pose);
  rec.scan.sensor_pose = {snap(mount.x), snap(mount.y), snap(mount.theta)};
  rec.stamp = r.finite(base + 11, "timestamp");
  return rec;
}

bool is_record_name(const std::string& s) {
  for (char c : s)
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return !s.empty();
}

void apply_offsets(std::vector<CarmenRecord>& records, const LaserOffsets& off) {
  // GMapping's CARMEN reader does the same: the rear laser faces backwards.
  const world::Pose2 front(off.front_x, off.front_y, off.front_theta);
  const world::Pose2 rear(off.rear_x, off.rear_y, M_PI + off.rear_theta);
  for (CarmenRecord& rec : records) {
    if (rec.kind == CarmenRecord::Kind::kFrontLaser) rec.scan.sensor_pose = front;
    if (rec.kind == CarmenRecord::Kind::kRearLaser) rec.scan.sensor_pose = rear;
  }
}

// ODOM x y theta tv rv accel ts [host logger_ts]; TRUEPOS x y theta odom_x odom_y odom_theta ts [...]
CarmenRecord read_pose_record(const FieldReader& r, bool true_pose) {
  r.expect_count_between(8, 10, true_pose ? "TRUEPOS x y theta odom_x odom_y odom_theta timestamp [host logger_ts]"
                                          : "ODOM x y theta tv rv accel timestamp [host logger_ts]");
  CarmenRecord rec;
  rec.kind = true_pose ? CarmenRecord::Kind::kTruePose : CarmenRecord::Kind::kOdometry;
  rec.pose = read_pose(r, 1, "pose");
  if (true_pose) rec.odom_pose = read_pose(r, 4, "odom pose");
  // Resets in corrected logs carry junk stamps such as 8.6e-67: any number is accepted here.
  rec.stamp = r.finite(7, "timestamp");
  return rec;
}

// PARAM name value [host timestamp]: keeps the laser offsets, ignores the rest.
void read_param(const FieldReader& r, const std::vector<std::string>& fields, LaserOffsets& offsets) {
  r.expect_count_between(3, 5, "PARAM name value [host timestamp]");
  const std::string& key = fields[1];
  double* target = nullptr;
  if (key == "robot_frontlaser_offset") target = &offsets.front_x;
  if (key == "robot_frontlaser_side_offset") target = &offsets.front_y;
  if (key == "robot_frontlaser_angular_offset") target = &offsets.front_theta;
  if (key == "robot_rearlaser_offset") target = &offsets.rear_x;
  if (key == "robot_rearlaser_side_offset") target = &offsets.rear_y;
  if (key == "robot_rearlaser_angular_offset") target = &offsets.rear_theta;
  if (target) *target = r.finite(2, key + " value (metres or radians)");
}

// One line: a record appended to out.records, a PARAM kept in `offsets`, or
// a count. Throws world::InputError for a line that cannot be read.
void read_line(const std::string& line, const std::string& file, int line_number, const CarmenLogOptions& o,
               LaserOffsets& offsets, CarmenParse& out) {
  CarmenLogStats& st = out.stats;
  const std::vector<std::string> f = split_fields(line);
  if (f.empty()) return;
  if (f[0][0] == '#') {
    ++st.comments;
    return;
  }
  if (!is_record_name(f[0]) || line.find('\0') != std::string::npos)
    throw world::InputError(file, line_number, "",
                            "expected a record name such as FLASER or ODOM, got '" + f[0].substr(0, 20) + "'");
  const FieldReader r(f, file, line_number);
  const std::string& name = f[0];
  CarmenRecord rec;
  if (name == "FLASER" || name == "RLASER") {
    rec = read_flaser(r, o);
    rec.kind = name == "FLASER" ? CarmenRecord::Kind::kFrontLaser : CarmenRecord::Kind::kRearLaser;
    ++(name == "FLASER" ? st.front_scans : st.rear_scans);
  } else if (name == "ROBOTLASER1") {
    rec = read_robotlaser(r, o);
    ++st.robot_laser_scans;
  } else if (name == "ODOM" || name == "TRUEPOS") {
    rec = read_pose_record(r, name == "TRUEPOS");
    ++(name == "ODOM" ? st.odometry_lines : st.true_poses);
  } else if (name == "CAMDET" || name == "CAMNODET") {
    rec.kind = CarmenRecord::Kind::kCamera;
    rec.detection = *parse_pixel_detection(line, file, line_number);
    rec.stamp = rec.detection.stamp;
    ++st.camera_lines;
  } else {
    if (name == "PARAM") {
      read_param(r, f, offsets);
      ++st.params;
    } else {
      ++st.other_records;
    }
    return;
  }
  rec.line = line_number;
  out.records.push_back(std::move(rec));
}

}  // namespace

void carmen_beam_angles(int beams, CarmenBeamAngles convention, double* angle_min, double* angle_increment) {
  double step = beams > 1 ? M_PI / (beams - 1) : 0.0;
  if (beams == 180 || beams == 181) step = 1.0 * kDegree;
  if (beams == 360 || beams == 361) step = 0.5 * kDegree;
  if (beams == 400 || beams == 401) step = 0.25 * kDegree;
  *angle_increment = step;
  *angle_min = convention == CarmenBeamAngles::kFromMinus90 ? -M_PI / 2.0 : -0.5 * step * (beams - 1);
}

CarmenParse parse_carmen_text(const std::string& text, const std::string& file, const CarmenLogOptions& o) {
  CarmenParse out;
  LaserOffsets offsets;
  std::size_t start = 0;
  int line_number = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    ++out.stats.lines;
    try {
      read_line(line, file, line_number, o, offsets, out);
    } catch (const world::InputError& e) {
      if (o.corrupt_lines == CorruptLinePolicy::kFatal) throw;
      ++out.stats.corrupt_lines;
      out.problems.push_back(e.what());
    }
  }
  apply_offsets(out.records, offsets);
  return out;
}

}  // namespace sim::logs_detail
