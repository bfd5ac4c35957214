#include "bag_stream.h"

#include <algorithm>
#include <cstdio>

#include "world/input_error.h"

namespace sim {
namespace {

bool is_tf_topic(const std::string& topic) { return topic == "/tf" || topic == "/tf_static"; }

bool is_tf_type(const std::string& type) { return type == "tf/tfMessage" || is_ros_type(type, "tf2_msgs", "TFMessage"); }

bool is_pose_type(const std::string& type) {
  return is_ros_type(type, "geometry_msgs", "PoseStamped") || is_ros_type(type, "geometry_msgs", "PoseWithCovarianceStamped");
}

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

bool is_image_type(const std::string& type) {
  return is_ros_type(type, "sensor_msgs", "Image") || is_ros_type(type, "sensor_msgs", "CompressedImage");
}

bool is_camera_info_type(const std::string& type) { return is_ros_type(type, "sensor_msgs", "CameraInfo"); }

// Odometry sorts before a scan with the same stamp (the filter moves, then
// weighs: the paper's Table 1), camera frames after it (as the simulator
// sends them).
int rank(const world::Measurement& m) {
  return std::holds_alternative<world::LaserScan>(m) ? 1 : std::holds_alternative<world::CameraFrame>(m) ? 2 : 0;
}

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

// The topic an option names, or with by_type and an empty option the bag's
// one topic whose type `fits`; "" when there is none (and none is allowed).
std::string pick_topic(const std::vector<BagMessageRef>& messages, const std::string& option, bool by_type,
                       bool (*fits)(const std::string&), const char* what, const char* role,
                       const char* option_name, const std::string& path) {
  if (!option.empty() || !by_type) return option;
  std::vector<std::string> found;
  for (const BagMessageRef& m : messages)
    if (fits(*m.type) && std::find(found.begin(), found.end(), *m.topic) == found.end()) found.push_back(*m.topic);
  if (found.size() <= 1) return found.empty() ? "" : found.front();
  std::string list;
  for (const std::string& t : found) list += (list.empty() ? "" : ", ") + t;
  throw world::InputError(path, 0, option_name,
                          std::string("expected one ") + what + " topic, found " + std::to_string(found.size()) +
                              " (" + list + "): choose one with --topic " + role + "=NAME");
}

// The camera topics: those the option names (each must hold images), or
// every Image and CompressedImage topic; each with its camera id (two topics
// of one camera: an error) and its camera's first CameraInfo, if any.
std::vector<BagCamera> pick_cameras(const std::vector<BagMessageRef>& messages, const std::vector<std::string>& named,
                                    MessageEncoding e, const std::string& path) {
  std::vector<BagCamera> out;
  const auto add = [&](const std::string& topic, const std::string& type) {
    for (const BagCamera& c : out)
      if (c.topic == topic) return;
    BagCamera c;
    c.id = camera_id_of_topic(topic);
    c.topic = topic;
    c.type = type;
    for (const BagCamera& other : out)
      if (other.id == c.id)
        throw world::InputError(path, 0, topic,
                                "expected one image topic per camera, " + other.topic + " and " + topic +
                                    " are both camera " + c.id + ": choose one with --topic camera=NAME");
    out.push_back(c);
  };
  if (!named.empty()) {
    for (const std::string& topic : named) {
      const auto m = std::find_if(messages.begin(), messages.end(), [&](const BagMessageRef& r) { return *r.topic == topic; });
      if (m == messages.end())
        throw world::InputError(path, 0, topic, "a camera topic with messages (camera_topics), the bag has none on it");
      if (!is_image_type(*m->type))
        throw world::InputError(path, 0, topic, "a sensor_msgs/Image or CompressedImage topic (camera_topics), got " + *m->type);
      add(topic, *m->type);
    }
  } else {
    for (const BagMessageRef& m : messages)
      if (is_image_type(*m.type)) add(*m.topic, *m.type);
  }
  std::size_t index = 0;
  for (const BagMessageRef& m : messages) {
    const std::size_t this_index = index++;
    if (!is_camera_info_type(*m.type)) continue;
    const std::string id = camera_id_of_topic(*m.topic);
    for (BagCamera& c : out)
      if (c.id == id && !c.info) {
        c.info = decode_camera_info(*m.data, path, "message " + std::to_string(this_index) + " on " + *m.topic, e);
        if (c.info->width == 0 || c.info->height == 0)
          throw world::InputError(path, 0, "message " + std::to_string(this_index) + " on " + *m.topic,
                                  "expected a CameraInfo with the image's width and height, got " +
                                      std::to_string(c.info->width) + "x" + std::to_string(c.info->height));
      }
  }
  return out;
}

// Scans, odometry (a topic's or tf's), reference poses, in the bag's order;
// `scan_frame` gets the scans' frame.
class Decoder {
 public:
  Decoder(const std::string& path, MessageEncoding encoding, BagStream& out) : path_(path), e_(encoding), out_(out) {}

  // frames: in_order's camera frames, in that order.
  std::vector<world::Measurement> decode(const std::vector<BagMessageRef>& messages, const std::string& odom_frame,
                                         const std::string& base_frame, std::string& scan_frame,
                                         std::vector<BagFrame>& frames) {
    std::vector<world::Measurement> in_order;
    double last_record_time = -1.0;
    std::size_t index = 0;
    RosBagStats& st = out_.stats;
    for (const BagMessageRef& m : messages) {
      const std::string& topic = *m.topic;
      const std::string where = "message " + std::to_string(index++) + " on " + topic;
      if (m.record_time < last_record_time) ++st.record_time_steps_back;
      last_record_time = m.record_time;
      if (topic == out_.scan_topic) {
        expect_type(m, "sensor_msgs", "LaserScan");
        const RosLaserScan scan = decode_laser_scan(*m.data, path_, where, e_);
        scan_frame = strip_frame_slash(scan.header.frame_id);
        in_order.push_back(to_world_scan(scan));
        ++st.scans;
      } else if (is_tf_topic(topic) && is_tf_type(*m.type)) {
        ++st.tf_messages;
        for (const RosTransform& t : decode_tf_message(*m.data, path_, where, e_))
          if (out_.odometry_topic.empty() && strip_frame_slash(t.header.frame_id) == odom_frame &&
              strip_frame_slash(t.child_frame_id) == base_frame)
            in_order.push_back(world::OdometryReading{t.header.stamp, planar_pose(t.translation, t.rotation)});
      } else if (!out_.odometry_topic.empty() && topic == out_.odometry_topic) {
        expect_type(m, "nav_msgs", "Odometry");
        const RosOdometry od = decode_odometry(*m.data, path_, where, e_);
        in_order.push_back(world::OdometryReading{od.header.stamp, planar_pose(od.position, od.orientation)});
      } else if (!out_.reference_topic.empty() && topic == out_.reference_topic) {
        if (!is_pose_type(*m.type))
          throw world::InputError(path_, 0, topic,
                                  "expected a geometry_msgs/PoseStamped or PoseWithCovarianceStamped topic, got " + *m.type);
        const bool covariance = is_ros_type(*m.type, "geometry_msgs", "PoseWithCovarianceStamped");
        const RosPoseStamped p = decode_pose_stamped(*m.data, path_, where, covariance, e_);
        in_order.push_back(world::GroundTruth{p.header.stamp, planar_pose(p.position, p.orientation)});
        ++st.reference_poses;
      } else if (BagCamera* camera = camera_of(topic)) {
        in_order.push_back(frame(m, *camera, where, frames));
        ++st.images;
      }
    }
    return in_order;
  }

 private:
  BagCamera* camera_of(const std::string& topic) {
    for (BagCamera& c : out_.cameras)
      if (c.topic == topic) return &c;
    return nullptr;
  }

  // The frame, its pixels checked now (they are decoded again when the
  // player hands the frame on, so a bad image stops the replay before it
  // starts), its size against the camera's CameraInfo and earlier frames.
  world::CameraFrame frame(const BagMessageRef& m, BagCamera& camera, const std::string& where,
                           std::vector<BagFrame>& frames) const {
    const bool compressed = is_ros_type(*m.type, "sensor_msgs", "CompressedImage");
    BagFrame f{m.data, m.load, compressed, where};
    const std::string bytes = f.bytes();
    double stamp = 0.0;
    int width = 0, height = 0;
    if (compressed) {
      const RosCompressedImage c = decode_compressed_image(bytes, path_, where, e_);
      const cv::Mat pixels = compressed_to_bgr(c, path_, where);
      stamp = c.header.stamp, width = pixels.cols, height = pixels.rows;
    } else {
      const RosImage image = decode_image(bytes, path_, where, e_);
      check_image(image, path_, where);
      stamp = image.header.stamp, width = static_cast<int>(image.width), height = static_cast<int>(image.height);
    }
    const auto size = [](int w, int h) { return std::to_string(w) + "x" + std::to_string(h); };
    if (camera.info && (static_cast<int>(camera.info->width) != width || static_cast<int>(camera.info->height) != height))
      throw world::InputError(path_, 0, where,
                              "expected the image size its CameraInfo gives, " +
                                  size(static_cast<int>(camera.info->width), static_cast<int>(camera.info->height)) +
                                  ", got " + size(width, height));
    if (camera.frames > 0 && (camera.width != width || camera.height != height))
      throw world::InputError(path_, 0, where,
                              "expected every frame of camera " + camera.id + " the size of its first, " +
                                  size(camera.width, camera.height) + ", got " + size(width, height));
    camera.width = width, camera.height = height;
    ++camera.frames;
    frames.push_back(std::move(f));
    return world::CameraFrame{stamp, camera.id, cv::Mat()};
  }

  void expect_type(const BagMessageRef& m, const char* package, const char* name) const {
    if (!is_ros_type(*m.type, package, name))
      throw world::InputError(path_, 0, *m.topic, std::string("a ") + package + "/" + name + " topic, got " + *m.type);
  }
  const std::string& path_;
  MessageEncoding e_;
  BagStream& out_;
};

// The laser offset: the first base_frame -> scan frame transform anywhere
// in the bag (the scans' frame is known only once a scan is read).
std::optional<world::Pose2> laser_offset_in(const std::vector<BagMessageRef>& messages, MessageEncoding e,
                                            const std::string& path, const std::string& base_frame,
                                            const std::string& scan_frame) {
  for (const BagMessageRef& m : messages) {
    if (!is_tf_topic(*m.topic) || !is_tf_type(*m.type)) continue;
    for (const RosTransform& t : decode_tf_message(*m.data, path, *m.topic, e))
      if (strip_frame_slash(t.header.frame_id) == base_frame && strip_frame_slash(t.child_frame_id) == scan_frame)
        return planar_pose(t.translation, t.rotation);
  }
  return std::nullopt;
}

// Sorting absorbs messages a little out of order; a clock that ran backwards
// for longer would interleave two stretches of the drive: refused. So is a
// clock that stopped while the robot drove (a paused /clock): the sort puts
// the odometry of the whole stall before its scans, which the filter would
// then weigh all at the stall's last pose.
void check_stamps(const std::vector<world::Measurement>& in_order, const std::string& path, RosBagStats& st) {
  constexpr double kMaxStepBackS = 10.0;
  constexpr std::size_t kMaxScansAtOneStamp = 10;
  double newest = -1.0;
  std::size_t scans_so_far = 0, poses_so_far = 0, frames_so_far = 0;
  double stalled_stamp = -1.0;
  std::size_t stalled_first = 0;  // the first scan (counted from 1) at stalled_stamp
  for (const world::Measurement& m : in_order) {
    const bool is_scan = std::holds_alternative<world::LaserScan>(m);
    const bool is_pose = std::holds_alternative<world::GroundTruth>(m);
    const bool is_frame = std::holds_alternative<world::CameraFrame>(m);
    // The message named below is the n-th of its kind, counted from 1.
    const std::size_t nth =
        is_scan ? ++scans_so_far : is_pose ? ++poses_so_far : is_frame ? ++frames_so_far : ++st.odometry;
    const double t = world::stamp_of(m);
    if (t < newest - kMaxStepBackS) {
      char what[240];
      std::snprintf(what, sizeof what,
                    "expected header stamps in time order: %s %zu (in file order) is stamped %.1f s before one "
                    "earlier in the file (at most %.0f s is sorted out)",
                    is_scan ? "scan" : is_pose ? "reference pose" : is_frame ? "camera frame" : "odometry reading", nth,
                    newest - t, kMaxStepBackS);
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
    if (t < newest) ++st.reordered;
    newest = std::max(newest, t);
  }
}

}  // namespace

cv::Mat frame_pixels(const BagFrame& f, MessageEncoding encoding, const std::string& path) {
  const std::string bytes = f.bytes();
  if (f.compressed) return compressed_to_bgr(decode_compressed_image(bytes, path, f.where, encoding), path, f.where);
  return image_to_bgr(decode_image(bytes, path, f.where, encoding), path, f.where);
}

bool is_ros_type(const std::string& type, const std::string& package, const std::string& name) {
  return type == package + "/" + name || type == package + "/msg/" + name;
}

world::OdometryReading interpolate_odometry(const world::OdometryReading& a, const world::OdometryReading& b,
                                            double stamp) {
  const double f = (stamp - a.stamp) / (b.stamp - a.stamp);
  const double x = a.pose.x + f * (b.pose.x - a.pose.x);
  const double y = a.pose.y + f * (b.pose.y - a.pose.y);
  const double theta = a.pose.theta + f * world::angle_difference(b.pose.theta, a.pose.theta);
  return {stamp, world::Pose2(x, y, world::normalize_angle(theta))};
}

BagStream build_bag_stream(const std::vector<BagMessageRef>& messages, MessageEncoding encoding,
                           const RosBagOptions& o, const std::string& path, bool by_type) {
  BagStream out;
  out.scan_topic = pick_topic(messages, o.scan_topic, by_type,
                              [](const std::string& t) { return is_ros_type(t, "sensor_msgs", "LaserScan"); },
                              "sensor_msgs/LaserScan", "scan", "scan_topic", path);
  if (out.scan_topic.empty())
    throw world::InputError(path, 0, "scan_topic", "expected a sensor_msgs/LaserScan topic, the bag has none");
  if (o.odometry != RosOdometrySource::kTf)
    out.odometry_topic = pick_topic(messages, o.odometry_topic, by_type,
                                    [](const std::string& t) { return is_ros_type(t, "nav_msgs", "Odometry"); },
                                    "nav_msgs/Odometry", "odom", "odometry_topic", path);
  if (o.odometry == RosOdometrySource::kOdometryTopic && out.odometry_topic.empty())
    throw world::InputError(path, 0, "odometry_topic", "expected a nav_msgs/Odometry topic (odometry: topic), the bag has none");
  // auto: the odometry topic only when it has messages, /tf otherwise.
  if (o.odometry == RosOdometrySource::kAuto &&
      std::none_of(messages.begin(), messages.end(),
                   [&](const BagMessageRef& m) { return *m.topic == out.odometry_topic; }))
    out.odometry_topic.clear();
  const bool odometry_from_topic = !out.odometry_topic.empty();
  out.reference_topic = pick_topic(messages, o.reference_topic, by_type, is_pose_type,
                                   "geometry_msgs/PoseStamped or PoseWithCovarianceStamped", "reference",
                                   "reference_topic", path);
  const std::string odom = strip_frame_slash(o.odom_frame), base = strip_frame_slash(o.base_frame);
  // 1. Messages to measurements, in the bag's order.
  out.cameras = pick_cameras(messages, o.camera_topics, encoding, path);
  std::string scan_frame;
  std::vector<BagFrame> frames;
  std::vector<world::Measurement> in_order =
      Decoder(path, encoding, out).decode(messages, odom, base, scan_frame, frames);
  if (out.stats.scans == 0)
    throw world::InputError(path, 0, out.scan_topic, "sensor_msgs/LaserScan messages on this topic, found none");
  // 2. The laser offset.
  const std::optional<world::Pose2> offset = laser_offset_in(messages, encoding, path, base, scan_frame);
  out.stats.laser_offset_from_tf = offset.has_value();
  out.laser_offset = offset.value_or(world::Pose2());
  for (world::Measurement& m : in_order)
    if (auto* s = std::get_if<world::LaserScan>(&m)) s->sensor_pose = out.laser_offset;
  // 3. Time order, odometry at the scans.
  check_stamps(in_order, path, out.stats);
  if (out.stats.odometry == 0)
    throw world::InputError(path, 0, odometry_from_topic ? out.odometry_topic : "/tf",
                            odometry_from_topic ? "nav_msgs/Odometry messages, found none"
                                                : "transforms " + odom + " -> " + base + ", found none");
  // Time order by header stamps; the bag's order breaks ties (README "Time").
  // The frames' pixels follow their frames: the k-th frame of the sorted
  // stream is the one at frame_of[k].
  std::vector<std::size_t> frame_of;
  {
    std::vector<std::pair<world::Measurement, std::size_t>> keyed;
    keyed.reserve(in_order.size());
    std::size_t k = 0;
    for (world::Measurement& m : in_order) {
      const bool is_frame = std::holds_alternative<world::CameraFrame>(m);
      keyed.emplace_back(std::move(m), is_frame ? k++ : 0);
    }
    std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) {
      const double ta = world::stamp_of(a.first), tb = world::stamp_of(b.first);
      return ta < tb || (ta == tb && rank(a.first) < rank(b.first));
    });
    in_order.clear();
    for (auto& [m, index] : keyed) {
      if (std::holds_alternative<world::CameraFrame>(m)) frame_of.push_back(index);
      in_order.push_back(std::move(m));
    }
  }
  out.frames.reserve(frames.size());
  for (std::size_t index : frame_of) out.frames.push_back(frames[index]);
  out.stream = o.interpolate_odometry ? with_odometry_at_scans(in_order, out.stats.odometry_interpolated)
                                      : std::move(in_order);
  const OdometryFaultInjector faults = apply_odometry_faults(out.stream, o.odometry_faults, o.odometry_faults_seed);
  out.stats.odometry_faulty = faults.readings_changed();
  out.stats.odometry_dropped = faults.readings_dropped();
  return out;
}

}  // namespace sim
