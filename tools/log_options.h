#pragma once
// The log players' options from the command line, for dsmcl replay and
// dsmcl calibrate --log: --log-option key=value and --topic role=NAME.

#include <string>
#include <vector>

#include "world/yaml_reader.h"

namespace tools {

// "key=value" options as a YAML mapping, for the players' strict loaders.
world::YamlNode options_node(const std::vector<std::string>& kvs);

// --topic role=name as the bag players' option of that role, key=value
// (scan, odom, reference; camera=NAME repeatable: the camera_topics list).
std::vector<std::string> topic_options(const std::vector<std::string>& topics);

}  // namespace tools
