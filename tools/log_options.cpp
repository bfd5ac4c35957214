#include "log_options.h"

#include <map>

#include "world/input_error.h"

namespace tools {

world::YamlNode options_node(const std::vector<std::string>& kvs) {
  std::string text;
  for (const auto& kv : kvs) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw world::InputError("--log-option", 0, kv, "expected key=value");
    text += kv.substr(0, eq) + ": " + kv.substr(eq + 1) + "\n";
  }
  return world::YamlNode::load_string(text.empty() ? "{}" : text, "--log-option");
}

std::vector<std::string> topic_options(const std::vector<std::string>& topics) {
  static const std::map<std::string, std::string> kRoles = {
      {"scan", "scan_topic"}, {"odom", "odometry_topic"}, {"reference", "reference_topic"}, {"camera", "camera_topics"}};
  std::vector<std::string> out;
  std::string cameras;
  for (const auto& kv : topics) {
    const auto eq = kv.find('=');
    const auto role = eq == std::string::npos ? kRoles.end() : kRoles.find(kv.substr(0, eq));
    if (role == kRoles.end() || eq + 1 == kv.size())
      throw world::InputError("--topic", 0, kv, "expected scan=NAME, odom=NAME, reference=NAME or camera=NAME");
    const std::string quoted = "\"" + kv.substr(eq + 1) + "\"";
    if (role->first == "camera") cameras += (cameras.empty() ? "" : ", ") + quoted;
    else out.push_back(role->second + "=" + quoted);
  }
  if (!cameras.empty()) out.push_back("camera_topics=[" + cameras + "]");
  return out;
}

}  // namespace tools
