#include "sim/logs/ros_bag_player.h"

#include <filesystem>

#include "bag_stream.h"
#include "world/input_error.h"

namespace sim {

RosBagPlayer::RosBagPlayer(const std::string& path, const RosBagOptions& o) : path_(path), scan_topic_(o.scan_topic) {
  bag_ = std::make_unique<RosBag>(RosBag::read_file(path));
  const RosBag& bag = *bag_;
  std::vector<BagMessageRef> refs;
  refs.reserve(bag.messages().size());
  for (const RosBagMessage& m : bag.messages()) {
    const RosBagConnection& c = bag.connection_of(m);
    refs.push_back({&c.topic, &c.type, &m.data, m.record_time});
  }
  BagStream s = build_bag_stream(refs, MessageEncoding::kRos1, o, path, false);
  stats_ = s.stats;
  stats_.chunks = bag.chunks();
  laser_offset_ = s.laser_offset;
  stream_ = std::move(s.stream);
  frames_ = BagFrames(std::move(s.frames), std::move(s.cameras), MessageEncoding::kRos1, path);
}

std::optional<world::Measurement> RosBagPlayer::next() {
  while (cursor_ < stream_.size())
    if (auto m = frames_.hand_on(stream_[cursor_++])) return m;
  return std::nullopt;
}

std::string RosBagPlayer::description() const {
  return "rosbag: " + std::filesystem::path(path_).filename().string() + " (" + scan_topic_ + ")";
}

RosBagOptions load_ros_bag_options(const world::YamlNode& node, const RosBagOptions& defaults) {
  node.expect_map();
  node.allow_only({"scan_topic", "odometry", "odometry_topic", "reference_topic", "odom_frame", "base_frame",
                   "interpolate_odometry", "odometry_faults", "camera_topics"});
  RosBagOptions o = defaults;
  o.scan_topic = node.get_string("scan_topic", o.scan_topic);
  if (auto n = node.child("odometry")) {
    const std::string v = n->as_string();
    if (v == "auto") o.odometry = RosOdometrySource::kAuto;
    else if (v == "topic") o.odometry = RosOdometrySource::kOdometryTopic;
    else if (v == "tf") o.odometry = RosOdometrySource::kTf;
    else n->fail("expected one of auto | topic | tf");
  }
  o.odometry_topic = node.get_string("odometry_topic", o.odometry_topic);
  o.reference_topic = node.get_string("reference_topic", o.reference_topic);
  o.odom_frame = node.get_string("odom_frame", o.odom_frame);
  o.base_frame = node.get_string("base_frame", o.base_frame);
  o.interpolate_odometry = node.get_bool("interpolate_odometry", o.interpolate_odometry);
  if (auto n = node.child("odometry_faults")) o.odometry_faults = parse_odometry_faults(*n);
  if (auto n = node.child("camera_topics")) {
    n->expect_sequence();
    o.camera_topics.clear();
    for (const world::YamlNode& t : n->elements()) o.camera_topics.push_back(t.as_string());
  }
  return o;
}

}  // namespace sim
