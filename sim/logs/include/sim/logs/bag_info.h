#pragma once
// `dsmcl replay --list`: what a bag holds, as `ros2 bag info` prints it
// (files, storage, duration, start and end, message count, then per topic
// its type, message count, rate and serialization), for ROS 2 bags
// (ros2_bag.h) and ROS 1 bags (ros_bag.h) alike. Times are the recorder's
// (log times), printed in UTC.

#include <string>

namespace sim {

// A bare MCAP file with a summary and message indexes is listed from them
// (mcap_summary.h: no chunk read); anything else is read whole. Throws
// world::InputError for a bag that does not read (as the players do).
std::string bag_info(const std::string& path);
// The same, reading every message (what the summary must agree with).
std::string bag_info_read_whole(const std::string& path);

}  // namespace sim
