#include "sim/logs/bag_info.h"

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <algorithm>
#include <map>
#include <optional>
#include <vector>

#include "sim/logs/mcap_summary.h"
#include "sim/logs/ros2_bag.h"
#include "sim/logs/ros_bag.h"

namespace fs = std::filesystem;

namespace sim {
namespace {

struct TopicInfo {
  std::string name, type, format;
  std::size_t count = 0;
  double first = 0.0, last = 0.0;  // log times, seconds
};

std::string utc(double t) {
  const auto secs = static_cast<std::time_t>(t);
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char b[64], out[96];
  std::strftime(b, sizeof b, "%b %e %Y %H:%M:%S", &tm);
  std::snprintf(out, sizeof out, "%s UTC (%.3f)", b, t);
  return out;
}

// Each topic's messages counted (and their first and last log times) from
// `times[i]`, the log time of message i, seconds, and `topic_of[i]` its topic.
void count(std::vector<TopicInfo>& topics, const std::vector<double>& times, const std::vector<std::size_t>& topic_of) {
  for (std::size_t i = 0; i < times.size(); ++i) {
    TopicInfo& t = topics[topic_of[i]];
    if (t.count == 0) t.first = times[i];
    t.last = times[i];
    ++t.count;
  }
}

std::string format(const std::vector<std::string>& files, std::uintmax_t bytes, const std::string& storage,
                   const std::vector<TopicInfo>& topics) {
  std::size_t messages = 0;
  for (const TopicInfo& t : topics) messages += t.count;
  double start = 0.0, end = 0.0;
  bool any = false;
  for (const TopicInfo& t : topics) {
    if (t.count == 0) continue;
    start = any ? std::min(start, t.first) : t.first;
    end = any ? std::max(end, t.last) : t.last;
    any = true;
  }
  std::string s;
  char line[512];
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::snprintf(line, sizeof line, "%-19s%s\n", i == 0 ? "Files:" : "", files[i].c_str());
    s += line;
  }
  std::snprintf(line, sizeof line, "%-19s%.1f MiB\n%-19s%s\n%-19s%.3f s\n", "Bag size:", bytes / 1048576.0,
                "Storage id:", storage.c_str(), "Duration:", end - start);
  s += line;
  if (any) s += "Start:             " + utc(start) + "\nEnd:               " + utc(end) + "\n";
  std::snprintf(line, sizeof line, "%-19s%zu\n", "Messages:", messages);
  s += line;
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const TopicInfo& t = topics[i];
    const double span = t.last - t.first;
    char rate[32] = "-";
    if (t.count > 1 && span > 0) std::snprintf(rate, sizeof rate, "%.2f Hz", (t.count - 1) / span);
    std::snprintf(line, sizeof line, "%-19sTopic: %s | Type: %s | Count: %zu | Rate: %s | Serialization Format: %s\n",
                  i == 0 ? "Topic information:" : "", t.name.c_str(), t.type.c_str(), t.count, rate,
                  t.format.c_str());
    s += line;
  }
  return s;
}

std::uintmax_t size_of(const std::vector<std::string>& files) {
  std::uintmax_t n = 0;
  for (const auto& f : files) n += fs::file_size(f);
  return n;
}

// A bare MCAP file listed from its summary and message indexes, when it has them.
std::optional<std::string> from_summary(const std::string& path) {
  if (fs::path(path).extension() != ".mcap" || fs::is_directory(path)) return std::nullopt;
  const auto summary = read_mcap_summary(path);
  if (!summary) return std::nullopt;
  std::vector<TopicInfo> topics;
  for (const McapTopicSummary& t : *summary)
    topics.push_back({t.topic, t.type, t.message_encoding, t.count, 1e-9 * static_cast<double>(t.first_time),
                      1e-9 * static_cast<double>(t.last_time)});
  return format({path}, size_of({path}), "mcap", topics);
}

}  // namespace

std::string bag_info(const std::string& path) {
  std::vector<TopicInfo> topics;
  std::vector<double> times;
  std::vector<std::size_t> topic_of;
  if (fs::path(path).extension() == ".bag") {
    const RosBag bag = RosBag::read_file(path);
    std::map<std::uint32_t, std::size_t> index;  // connection -> topic: ROS 1 has a connection per publisher
    std::map<std::string, std::size_t> by_name;
    for (const auto& [id, c] : bag.connections()) {
      auto [it, added] = by_name.emplace(c.topic, topics.size());
      if (added) topics.push_back({c.topic, c.type, "ros1"});
      index[id] = it->second;
    }
    for (const RosBagMessage& m : bag.messages()) {
      times.push_back(m.record_time);
      topic_of.push_back(index.at(bag.connection_of(m).id));
    }
    count(topics, times, topic_of);
    return format({path}, size_of({path}), "rosbag v2.0", topics);
  }
  if (auto listed = from_summary(path)) return *listed;
  return bag_info_read_whole(path);
}

std::string bag_info_read_whole(const std::string& path) {
  std::vector<TopicInfo> topics;
  std::vector<double> times;
  std::vector<std::size_t> topic_of;
  // Only the log times are needed: every message's bytes stay in an MCAP file.
  const Ros2Bag bag = Ros2Bag::open(path, [](const std::string&) { return true; });
  for (const Ros2Topic& t : bag.topics()) topics.push_back({t.name, t.type, t.serialization_format});
  for (const Ros2Message& m : bag.messages()) {
    times.push_back(1e-9 * static_cast<double>(m.log_time));
    topic_of.push_back(m.topic);
  }
  count(topics, times, topic_of);
  return format(bag.files(), size_of(bag.files()), bag.storage(), topics);
}

}  // namespace sim
