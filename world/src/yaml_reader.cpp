#include "world/yaml_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "world/input_error.h"
#include "world/input_file.h"

namespace world {
namespace {

int line_of(const YAML::Node& n) {
  if (!n.IsDefined()) return 0;
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

// Aliases make the tree a graph: `&a [*a]` refers to itself (a cycle, walked
// forever) and ten levels of ten aliases each expand to 10^10 nodes (walked
// for hours). Every reader walks the tree as a tree, so both are refused here
// (the nesting and the number of nodes with aliases expanded), with the line.
constexpr int kMaxDepth = 64;
constexpr std::size_t kMaxNodes = 1000000;

void check_duplicates(const YAML::Node& n, const std::string& file, const std::string& path, int depth,
                      std::size_t& nodes) {
  if (depth > kMaxDepth)
    throw InputError(file, line_of(n), path,
                     "expected at most " + std::to_string(kMaxDepth) + " levels of nesting (an alias that refers to itself?)");
  if (++nodes > kMaxNodes)
    throw InputError(file, line_of(n), path,
                     "expected at most " + std::to_string(kMaxNodes) + " values with aliases expanded (aliases of aliases?)");
  if (n.IsMap()) {
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (!it->first.IsScalar())
        throw InputError(file, line_of(it->first), path, "expected plain keys (a key that is a list or a mapping)");
      const std::string key = it->first.Scalar();
      const std::string child = path.empty() ? key : path + "." + key;
      if (!seen.insert(key).second)
        throw InputError(file, line_of(it->first), child, "duplicate key (each key may appear once)");
      check_duplicates(it->second, file, child, depth + 1, nodes);
    }
  } else if (n.IsSequence()) {
    std::size_t i = 0;
    for (auto it = n.begin(); it != n.end(); ++it, ++i)
      check_duplicates(*it, file, path + "[" + std::to_string(i) + "]", depth + 1, nodes);
  }
}

void check_duplicates(const YAML::Node& n, const std::string& file) {
  std::size_t nodes = 0;
  check_duplicates(n, file, "", 0, nodes);
}

YAML::Node parse(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax error: " + e.msg);
  }
}

}  // namespace

YamlNode YamlNode::load_file(const std::string& path) {
  return YamlNode(parse(read_input_file(path, "a readable YAML file"), path), path, "");
}

YamlNode YamlNode::load_string(const std::string& text, const std::string& file_name) {
  return YamlNode(parse(text, file_name), file_name, "");
}

YamlNode::YamlNode(YAML::Node node, std::string file, std::string key_path)
    : node_(std::move(node)), file_(std::make_shared<const std::string>(std::move(file))), key_path_(std::move(key_path)) {
  if (key_path_.empty()) check_duplicates(node_, *file_);
}

YamlNode::YamlNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string key_path, int line_hint)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)), line_hint_(line_hint) {}

int YamlNode::line() const { return node_.IsDefined() ? line_of(node_) : line_hint_; }

bool YamlNode::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

std::size_t YamlNode::size() const { return node_.size(); }

std::string YamlNode::child_path(const std::string& key) const {
  return key_path_.empty() ? key : key_path_ + "." + key;
}

YamlNode YamlNode::operator[](const std::string& key) const {
  expect_map();
  YAML::Node c = node_[key];
  if (!c.IsDefined()) throw InputError(*file_, line(), child_path(key), "missing required key");
  return YamlNode(c, file_, child_path(key), line());
}

std::optional<YamlNode> YamlNode::child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return (*this)[key];
}

YamlNode YamlNode::at(std::size_t index) const {
  expect_sequence();
  if (index >= node_.size())
    throw InputError(*file_, line(), key_path_, "expected at least " + std::to_string(index + 1) + " elements");
  return YamlNode(node_[index], file_, key_path_ + "[" + std::to_string(index) + "]", line());
}

std::vector<YamlNode> YamlNode::elements() const {
  expect_sequence();
  std::vector<YamlNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i));
  return out;
}

std::vector<std::string> YamlNode::keys() const {
  expect_map();
  std::vector<std::string> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.Scalar());
  return out;
}

void YamlNode::allow_only(std::initializer_list<const char*> allowed) const {
  allow_only(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void YamlNode::allow_only(const std::vector<std::string>& allowed) const {
  expect_map();
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == key;
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(*file_, line_of(it->first), child_path(key), "unknown key (expected one of: " + list + ")");
    }
  }
}

void YamlNode::expect_map() const {
  if (!node_.IsMap()) fail("expected a mapping (key: value pairs)");
}

void YamlNode::expect_sequence() const {
  if (!node_.IsSequence()) fail("expected a list");
}

void YamlNode::fail(const std::string& expected) const { throw InputError(*file_, line(), key_path_, expected); }

double YamlNode::as_double() const {
  if (!node_.IsScalar()) fail("expected a number");
  const std::string& s = node_.Scalar();
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) fail("expected a finite number, got '" + s + "'");
    return v;
  } catch (const std::logic_error&) {
    fail("expected a number, got '" + s + "'");
  }
}

int YamlNode::as_int() const {
  if (!node_.IsScalar()) fail("expected an integer");
  const std::string& s = node_.Scalar();
  try {
    std::size_t used = 0;
    const long v = std::stol(s, &used, 10);
    if (used != s.size() || v < -2147483647L || v > 2147483647L) fail("expected an integer, got '" + s + "'");
    return static_cast<int>(v);
  } catch (const std::logic_error&) {
    fail("expected an integer, got '" + s + "'");
  }
}

bool YamlNode::as_bool() const {
  if (!node_.IsScalar()) fail("expected true or false");
  const std::string& s = node_.Scalar();
  if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "False" || s == "no" || s == "off") return false;
  fail("expected true or false, got '" + s + "'");
}

std::string YamlNode::as_string() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

Eigen::Vector2d YamlNode::as_vec2() const {
  if (!node_.IsSequence() || node_.size() != 2) fail("expected a point [x, y] in metres");
  return {at(0).as_double(), at(1).as_double()};
}

std::vector<double> YamlNode::as_doubles() const {
  std::vector<double> out;
  for (const auto& e : elements()) out.push_back(e.as_double());
  return out;
}

double YamlNode::get_double(const std::string& key, double fallback) const {
  return has(key) ? (*this)[key].as_double() : fallback;
}
int YamlNode::get_int(const std::string& key, int fallback) const {
  return has(key) ? (*this)[key].as_int() : fallback;
}
bool YamlNode::get_bool(const std::string& key, bool fallback) const {
  return has(key) ? (*this)[key].as_bool() : fallback;
}
std::string YamlNode::get_string(const std::string& key, const std::string& fallback) const {
  return has(key) ? (*this)[key].as_string() : fallback;
}

std::string YamlNode::resolve_path(const std::string& path) const {
  namespace fs = std::filesystem;
  fs::path p(path);
  if (p.is_absolute()) return p.string();
  return (fs::path(*file_).parent_path() / p).lexically_normal().string();
}

double positive(const YamlNode& node) {
  const double v = node.as_double();
  if (!(v > 0.0)) node.fail("expected a number > 0, got " + node.as_string());
  return v;
}

double non_negative(const YamlNode& node) {
  const double v = node.as_double();
  if (v < 0.0) node.fail("expected a number >= 0, got " + node.as_string());
  return v;
}

double in_range(const YamlNode& node, double lo, double hi) {
  const double v = node.as_double();
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << "expected a number in [" << lo << ", " << hi << "], got " << node.as_string();
    node.fail(os.str());
  }
  return v;
}

}  // namespace world
