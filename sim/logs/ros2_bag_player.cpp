#include "sim/logs/ros2_bag_player.h"

#include <filesystem>

#include "bag_stream.h"
#include "world/input_error.h"

namespace sim {
namespace {

// The types we decode: their topics must hold CDR.
bool decoded_type(const std::string& type) {
  return is_ros_type(type, "sensor_msgs", "LaserScan") || is_ros_type(type, "nav_msgs", "Odometry") ||
         is_ros_type(type, "tf2_msgs", "TFMessage") || is_ros_type(type, "geometry_msgs", "PoseStamped") ||
         is_ros_type(type, "geometry_msgs", "PoseWithCovarianceStamped") || is_ros_type(type, "sensor_msgs", "Image") ||
         is_ros_type(type, "sensor_msgs", "CompressedImage") || is_ros_type(type, "sensor_msgs", "CameraInfo");
}

}  // namespace

Ros2BagPlayer::Ros2BagPlayer(const std::string& path, const Ros2BagOptions& o) : path_(path) {
  // Images stay in the file until a frame is handed on (bag_cameras.h).
  bag_ = std::make_unique<Ros2Bag>(Ros2Bag::open(path, [](const std::string& type) {
    return is_ros_type(type, "sensor_msgs", "Image") || is_ros_type(type, "sensor_msgs", "CompressedImage");
  }));
  const Ros2Bag& bag = *bag_;
  for (const Ros2Topic& t : bag.topics())
    if (decoded_type(t.type) && t.serialization_format != "cdr")
      throw world::InputError(path, 0, t.name, "expected CDR messages (serialization format cdr), got '" +
                                                   t.serialization_format + "'");
  std::vector<BagMessageRef> refs;
  refs.reserve(bag.messages().size());
  for (const Ros2Message& m : bag.messages()) {
    const Ros2Topic& t = bag.topics()[m.topic];
    BagMessageRef r{&t.name, &t.type, &m.data, 1e-9 * static_cast<double>(m.log_time)};
    if (m.in_file) r.load = [&bag, &m] { return bag.payload(m); };
    refs.push_back(std::move(r));
  }
  BagStream s = build_bag_stream(refs, MessageEncoding::kCdr, o, path, true);
  stats_ = s.stats;
  chunks_ = bag.chunks();
  laser_offset_ = s.laser_offset;
  scan_topic_ = s.scan_topic;
  odometry_topic_ = s.odometry_topic;
  reference_topic_ = s.reference_topic;
  stream_ = std::move(s.stream);
  frames_ = BagFrames(std::move(s.frames), std::move(s.cameras), MessageEncoding::kCdr, path);
}

std::optional<world::Measurement> Ros2BagPlayer::next() {
  while (cursor_ < stream_.size())
    if (auto m = frames_.hand_on(stream_[cursor_++])) return m;
  return std::nullopt;
}

std::string Ros2BagPlayer::description() const {
  std::filesystem::path p(path_);
  if (p.filename().empty()) p = p.parent_path();  // a bag folder given as "run/"
  return "ros2 bag: " + p.filename().string() + " (" + scan_topic_ + ")";
}

Ros2BagOptions load_ros2_bag_options(const world::YamlNode& node) {
  Ros2BagOptions o;
  static_cast<RosBagOptions&>(o) = load_ros_bag_options(node, o);
  return o;
}

}  // namespace sim
