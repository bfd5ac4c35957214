#include "sim/logs/ros_bag_player.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "sim/logs/ros_messages.h"
#include "world/input_error.h"

namespace sim {
namespace {

bool is_tf_topic(const std::string& topic) { return topic == "/tf" || topic == "/tf_static"; }

bool is_tf_type(const std::string& type) { return type == "tf/tfMessage" || type == "tf2_msgs/TFMessage"; }

world::Pose2 planar_pose(const Eigen::Vector3d& t, const Eigen::Vector4d& q) {
  return {t.x(), t.y(), yaw_of_quaternion(q)};
}

// A LaserScan as world::LaserScan: readings outside [range_min, range_max]
// or not finite are "no return", stored as range_max.
world::LaserScan to_world_scan(const RosLaserScan& s) {
  world::LaserScan out;
  out.stamp = s.header.stamp;
  out.angle_min = s.angle_min;
  out.angle_increment = s.angle_increment;
  out.range_min = s.range_min;
  out.range_max = s.range_max;
  out.ranges.reserve(s.ranges.size());
  for (float r : s.ranges) out.ranges.push_back(r >= s.range_min && r <= s.range_max ? r : s.range_max);
  return out;
}

// Odometry sorts before a scan with the same stamp (the filter moves, then
// weighs: the paper's Table 1).
int rank(const world::Measurement& m) { return std::holds_alternative<world::LaserScan>(m) ? 1 : 0; }

// The stamp-ordered stream with, before each scan that falls strictly
// between two odometry readings, a reading interpolated at its stamp: the
// filter then moves to where the robot was when the scan was taken, not up
// to one odometry period (0.1 s, several degrees while turning) earlier.
// Scans before the first or after the last reading get none (no extrapolation).
std::vector<world::Measurement> with_odometry_at_scans(const std::vector<world::Measurement>& sorted,
                                                       std::size_t& added) {
  // next_odometry[i]: the first odometry reading at index >= i, if any.
  std::vector<const world::OdometryReading*> next_odometry(sorted.size() + 1, nullptr);
  for (std::size_t i = sorted.size(); i-- > 0;) {
    const auto* od = std::get_if<world::OdometryReading>(&sorted[i]);
    next_odometry[i] = od ? od : next_odometry[i + 1];
  }
  std::vector<world::Measurement> out;
  out.reserve(2 * sorted.size());
  const world::OdometryReading* previous = nullptr;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const world::Measurement& m = sorted[i];
    if (const auto* od = std::get_if<world::OdometryReading>(&m)) previous = od;
    if (const auto* scan = std::get_if<world::LaserScan>(&m)) {
      const world::OdometryReading* next = next_odometry[i + 1];
      if (previous && next && previous->stamp < scan->stamp && scan->stamp < next->stamp) {
        out.emplace_back(interpolate_odometry(*previous, *next, scan->stamp));
        ++added;
      }
    }
    out.push_back(m);
  }
  return out;
}

// The laser offset: the first base_frame -> scan frame transform anywhere
// in the bag (the scans' frame is known only once a scan is read).
std::optional<world::Pose2> laser_offset_in(const RosBag& bag, const std::string& path, const std::string& base_frame,
                                            const std::string& scan_frame) {
  for (const RosBagMessage& m : bag.messages()) {
    const RosBagConnection& c = bag.connection_of(m);
    if (!is_tf_topic(c.topic) || !is_tf_type(c.type)) continue;
    for (const RosTransform& t : decode_tf_message(m.data, path, c.topic))
      if (strip_frame_slash(t.header.frame_id) == base_frame && strip_frame_slash(t.child_frame_id) == scan_frame)
        return planar_pose(t.translation, t.rotation);
  }
  return std::nullopt;
}

}  // namespace

world::OdometryReading interpolate_odometry(const world::OdometryReading& a, const world::OdometryReading& b,
                                            double stamp) {
  const double f = (stamp - a.stamp) / (b.stamp - a.stamp);
  const double x = a.pose.x + f * (b.pose.x - a.pose.x);
  const double y = a.pose.y + f * (b.pose.y - a.pose.y);
  const double theta = a.pose.theta + f * world::angle_difference(b.pose.theta, a.pose.theta);
  return {stamp, world::Pose2(x, y, world::normalize_angle(theta))};
}

RosBagPlayer::RosBagPlayer(const std::string& path, const RosBagOptions& o) : path_(path), scan_topic_(o.scan_topic) {
  const RosBag bag = RosBag::read_file(path);
  stats_.chunks = bag.chunks();
  const BagFrames frames{strip_frame_slash(o.odom_frame), strip_frame_slash(o.base_frame)};
  bool odometry_topic_used = o.odometry == RosOdometrySource::kOdometryTopic;
  if (o.odometry == RosOdometrySource::kAuto) {
    for (const RosBagMessage& m : bag.messages())
      if (bag.connection_of(m).topic == o.odometry_topic) odometry_topic_used = true;
  }
  // 1. Messages to measurements, in file order.
  std::string scan_frame;
  std::vector<world::Measurement> in_file_order = decode(bag, o, frames, odometry_topic_used, scan_frame);
  if (stats_.scans == 0)
    throw world::InputError(path, 0, o.scan_topic, "sensor_msgs/LaserScan messages on this topic, found none");
  // 2. The laser offset.
  const std::optional<world::Pose2> offset = laser_offset_in(bag, path, frames.base, scan_frame);
  stats_.laser_offset_from_tf = offset.has_value();
  laser_offset_ = offset.value_or(world::Pose2());
  // 3. Time order, odometry at the scans.
  // Sorting absorbs messages a little out of order; a clock that ran backwards
  // for longer would interleave two stretches of the drive: refused. So is a
  // clock that stopped while the robot drove (a paused /clock): the sort puts
  // the odometry of the whole stall before its scans, which the filter would
  // then weigh all at the stall's last pose.
  constexpr double kMaxStepBackS = 10.0;
  constexpr std::size_t kMaxScansAtOneStamp = 10;
  double newest = -1.0;
  std::size_t scans_so_far = 0;
  double stalled_stamp = -1.0;
  std::size_t stalled_first = 0;  // the first scan (counted from 1) at stalled_stamp
  for (world::Measurement& m : in_file_order) {
    if (auto* s = std::get_if<world::LaserScan>(&m)) s->sensor_pose = laser_offset_;
    const bool is_scan = std::holds_alternative<world::LaserScan>(m);
    // The message named below is the n-th of its kind, counted from 1.
    const std::size_t nth = is_scan ? ++scans_so_far : ++stats_.odometry;
    const double t = world::stamp_of(m);
    if (t < newest - kMaxStepBackS) {
      char what[240];
      std::snprintf(what, sizeof what,
                    "expected header stamps in time order: %s %zu (in file order) is stamped %.1f s before one "
                    "earlier in the file (at most %.0f s is sorted out)",
                    is_scan ? "scan" : "odometry reading", nth, newest - t, kMaxStepBackS);
      throw world::InputError(path, 0, "", what);
    }
    if (is_scan && t != stalled_stamp) {
      stalled_stamp = t;
      stalled_first = nth;
    } else if (is_scan && nth - stalled_first + 1 > kMaxScansAtOneStamp) {
      char what[240];
      std::snprintf(what, sizeof what,
                    "expected header stamps that advance: scans %zu to %zu (in file order) are all stamped %.3f s "
                    "(at most %zu in a row share a stamp)",
                    stalled_first, nth, t, kMaxScansAtOneStamp);
      throw world::InputError(path, 0, "", what);
    }
    if (t < newest) ++stats_.reordered;
    newest = std::max(newest, t);
  }
  if (stats_.odometry == 0)
    throw world::InputError(path, 0, odometry_topic_used ? o.odometry_topic : "/tf",
                            odometry_topic_used ? "nav_msgs/Odometry messages, found none"
                                                : "transforms " + frames.odom + " -> " + frames.base + ", found none");
  // Time order by header stamps; file order breaks ties (README "Time").
  std::stable_sort(in_file_order.begin(), in_file_order.end(), [](const auto& a, const auto& b) {
    const double ta = world::stamp_of(a), tb = world::stamp_of(b);
    return ta < tb || (ta == tb && rank(a) < rank(b));
  });
  stream_ = o.interpolate_odometry ? with_odometry_at_scans(in_file_order, stats_.odometry_interpolated)
                                   : std::move(in_file_order);
  const OdometryFaultInjector faults = apply_odometry_faults(stream_, o.odometry_faults, o.odometry_faults_seed);
  stats_.odometry_faulty = faults.readings_changed();
  stats_.odometry_dropped = faults.readings_dropped();
}

// Scans on the scan topic, odometry from the chosen source, in file order;
// `scan_frame` gets the scans' frame. Counts scans, tf messages and
// record-time steps back in stats_.
std::vector<world::Measurement> RosBagPlayer::decode(const RosBag& bag, const RosBagOptions& o, const BagFrames& frames,
                                                     bool odometry_topic_used, std::string& scan_frame) {
  std::vector<world::Measurement> in_file_order;
  double last_record_time = -1.0;
  std::size_t index = 0;
  for (const RosBagMessage& m : bag.messages()) {
    const RosBagConnection& c = bag.connection_of(m);
    const std::string where = "message " + std::to_string(index++) + " on " + c.topic;
    if (m.record_time < last_record_time) ++stats_.record_time_steps_back;
    last_record_time = m.record_time;
    if (c.topic == o.scan_topic) {
      if (c.type != "sensor_msgs/LaserScan")
        throw world::InputError(path_, 0, o.scan_topic, "a sensor_msgs/LaserScan topic, got " + c.type);
      const RosLaserScan scan = decode_laser_scan(m.data, path_, where);
      scan_frame = strip_frame_slash(scan.header.frame_id);
      in_file_order.push_back(to_world_scan(scan));
      ++stats_.scans;
    } else if (is_tf_topic(c.topic) && is_tf_type(c.type)) {
      ++stats_.tf_messages;
      for (const RosTransform& t : decode_tf_message(m.data, path_, where)) {
        const std::string parent = strip_frame_slash(t.header.frame_id);
        const std::string child = strip_frame_slash(t.child_frame_id);
        if (!odometry_topic_used && parent == frames.odom && child == frames.base)
          in_file_order.push_back(world::OdometryReading{t.header.stamp, planar_pose(t.translation, t.rotation)});
      }
    } else if (odometry_topic_used && c.topic == o.odometry_topic) {
      if (c.type != "nav_msgs/Odometry")
        throw world::InputError(path_, 0, o.odometry_topic, "a nav_msgs/Odometry topic, got " + c.type);
      const RosOdometry od = decode_odometry(m.data, path_, where);
      in_file_order.push_back(world::OdometryReading{od.header.stamp, planar_pose(od.position, od.orientation)});
    }
  }
  return in_file_order;
}

std::optional<world::Measurement> RosBagPlayer::next() {
  if (cursor_ >= stream_.size()) return std::nullopt;
  return stream_[cursor_++];
}

std::string RosBagPlayer::description() const {
  return "rosbag: " + std::filesystem::path(path_).filename().string() + " (" + scan_topic_ + ")";
}

RosBagOptions load_ros_bag_options(const world::YamlNode& node) {
  node.expect_map();
  node.allow_only({"scan_topic", "odometry", "odometry_topic", "odom_frame", "base_frame", "interpolate_odometry",
                   "odometry_faults"});
  RosBagOptions o;
  o.scan_topic = node.get_string("scan_topic", o.scan_topic);
  if (auto n = node.child("odometry")) {
    const std::string v = n->as_string();
    if (v == "auto") o.odometry = RosOdometrySource::kAuto;
    else if (v == "topic") o.odometry = RosOdometrySource::kOdometryTopic;
    else if (v == "tf") o.odometry = RosOdometrySource::kTf;
    else n->fail("expected one of auto | topic | tf");
  }
  o.odometry_topic = node.get_string("odometry_topic", o.odometry_topic);
  o.odom_frame = node.get_string("odom_frame", o.odom_frame);
  o.base_frame = node.get_string("base_frame", o.base_frame);
  o.interpolate_odometry = node.get_bool("interpolate_odometry", o.interpolate_odometry);
  if (auto n = node.child("odometry_faults")) o.odometry_faults = parse_odometry_faults(*n);
  return o;
}

}  // namespace sim
