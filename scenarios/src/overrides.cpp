#include "scenarios/overrides.h"

#include <cctype>

#include "world/input_error.h"

namespace scenarios {
namespace {

bool is_index(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

}  // namespace

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw world::InputError("--set", 0, text, "expected key.path=value");
  Override o;
  o.original = text;
  o.value_text = text.substr(eq + 1);
  std::string key = text.substr(0, eq);
  // a[2].b -> a.2.b
  std::string flat;
  for (char c : key) flat += (c == '[') ? '.' : (c == ']' ? '\0' : c);
  std::string part;
  for (char c : flat) {
    if (c == '\0') continue;
    if (c == '.') {
      if (part.empty()) throw world::InputError("--set", 0, key, "expected a key path without empty parts");
      o.path.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  if (part.empty()) throw world::InputError("--set", 0, key, "expected a key path without empty parts");
  o.path.push_back(part);
  return o;
}

void apply_overrides(YAML::Node& root, const std::vector<Override>& overrides) {
  for (const auto& o : overrides) {
    YAML::Node value;
    try {
      value = YAML::Load(o.value_text);
    } catch (const YAML::Exception& e) {
      throw world::InputError("--set", 0, o.original, "value is not valid YAML: " + e.msg);
    }
    if (!value.IsDefined() || value.IsNull()) value = YAML::Node(o.value_text);
    // yaml-cpp nodes are references: reset() moves the cursor, '=' would write through.
    YAML::Node cur;
    cur.reset(root);
    for (std::size_t i = 0; i + 1 < o.path.size(); ++i) {
      const std::string& p = o.path[i];
      YAML::Node next;
      if (cur.IsSequence() && is_index(p)) {
        const std::size_t k = std::stoul(p);
        if (k >= cur.size())
          throw world::InputError("--set", 0, o.original, "index " + p + " is past the end of the list");
        next.reset(cur[k]);
      } else if (cur.IsMap() || !cur.IsDefined() || cur.IsNull()) {
        next.reset(cur[p]);
      } else {
        throw world::InputError("--set", 0, o.original, "'" + p + "' is inside a value that is not a mapping");
      }
      cur.reset(next);
    }
    const std::string& last = o.path.back();
    if (cur.IsSequence() && is_index(last)) {
      const std::size_t k = std::stoul(last);
      if (k >= cur.size()) throw world::InputError("--set", 0, o.original, "index " + last + " is past the end of the list");
      cur[k] = value;
    } else if (cur.IsScalar()) {
      throw world::InputError("--set", 0, o.original, "cannot set a key inside a plain value");
    } else {
      cur[last] = value;
    }
  }
}

std::string loader_key_path(const Override& o) {
  std::string out;
  for (const auto& p : o.path) out += is_index(p) ? "[" + p + "]" : (out.empty() ? "" : ".") + p;
  return out;
}

world::InputError blame_override(const world::InputError& error, const std::vector<Override>& overrides,
                                 const std::string& file) {
  if (error.file() != file) return error;
  const std::string& key = error.key();
  for (auto o = overrides.rbegin(); o != overrides.rend(); ++o) {
    const std::string path = loader_key_path(*o);
    const bool at_or_below = key.compare(0, path.size(), path) == 0 &&
                             (key.size() == path.size() || key[path.size()] == '.' || key[path.size()] == '[');
    if (at_or_below)
      return world::InputError("--set", 0, o->original, (key == path ? "" : "'" + key + "': ") + error.expected());
  }
  return error;
}

}  // namespace scenarios
