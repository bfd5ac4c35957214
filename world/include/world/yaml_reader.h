#pragma once
// Strict YAML reading for every file a user writes (worlds, scenarios, maps).
// yaml-cpp 0.7 keeps the first of duplicate keys silently and its conversion
// errors name no key (DEPENDENCIES.md), so this wrapper checks both and
// reports file, line, key path and what was expected as world::InputError.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace world {

class YamlNode {
 public:
  // Throws InputError for a missing file, a syntax error or a duplicate key.
  static YamlNode load_file(const std::string& path);
  static YamlNode load_string(const std::string& text, const std::string& file_name);

  // Wraps an already-parsed node (checked for duplicate keys here too).
  YamlNode(YAML::Node node, std::string file, std::string key_path);

  const std::string& file() const { return *file_; }
  const std::string& key_path() const { return key_path_; }
  int line() const;  // 1-based; 0 when unknown
  const YAML::Node& raw() const { return node_; }

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool has(const std::string& key) const;
  std::size_t size() const;

  // Required child of a map / element of a sequence.
  YamlNode operator[](const std::string& key) const;
  YamlNode at(std::size_t index) const;
  std::optional<YamlNode> child(const std::string& key) const;
  std::vector<YamlNode> elements() const;  // sequence elements
  std::vector<std::string> keys() const;   // map keys in file order

  // Fails on any key not listed (a typo must not be silently ignored).
  void allow_only(std::initializer_list<const char*> allowed) const;
  void allow_only(const std::vector<std::string>& allowed) const;
  void expect_map() const;
  void expect_sequence() const;

  double as_double() const;
  int as_int() const;
  bool as_bool() const;
  std::string as_string() const;
  Eigen::Vector2d as_vec2() const;   // [x, y]
  std::vector<double> as_doubles() const;

  double get_double(const std::string& key, double fallback) const;
  int get_int(const std::string& key, int fallback) const;
  bool get_bool(const std::string& key, bool fallback) const;
  std::string get_string(const std::string& key, const std::string& fallback) const;

  // Throws InputError at this node: "<file>:<line>: '<key path>': <expected>".
  [[noreturn]] void fail(const std::string& expected) const;
  // Resolves a path written in this file relative to the file's folder.
  std::string resolve_path(const std::string& path) const;

 private:
  // yaml-cpp's Node::operator= writes through to the shared node, so
  // children are always built here, never by assigning into a copy.
  YamlNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string key_path, int line_hint);
  std::string child_path(const std::string& key) const;
  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string key_path_;
  int line_hint_ = 0;  // where a missing key's parent is, for the message
};

// Doubles with a checked range, for loaders: fails naming the key.
double positive(const YamlNode& node);
double non_negative(const YamlNode& node);
double in_range(const YamlNode& node, double lo, double hi);

}  // namespace world
