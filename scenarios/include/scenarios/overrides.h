#pragma once
// `--set key.path=value` overrides applied to a parsed YAML tree before it is
// validated, so an overridden value is checked like one written in the file.
// Paths use dots for mapping keys and numbers (or [n]) for list elements:
// `localizers.0.max_particles=2000`, `robot.start=[1, 2, 0]`.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "world/input_error.h"

namespace scenarios {

struct Override {
  std::vector<std::string> path;  // components
  std::string value_text;         // YAML flow text: 3, true, [1, 2], {a: 1}, name
  std::string original;           // as the user wrote it, for messages
};

// Throws world::InputError (file "--set") for text without '=' or an empty path.
Override parse_override(const std::string& key_equals_value);

// Applies in order. A missing mapping key is created (a typo is then caught
// by the strict loader as an unknown key); indexing past a list's end or into
// a scalar throws world::InputError naming the override.
void apply_overrides(YAML::Node& root, const std::vector<Override>& overrides);

// The key path the strict loader names for this override's key:
// `localizers[0].max_particles` for localizers.0.max_particles.
std::string loader_key_path(const Override& o);

// An error the strict loader raised in `file` about a key an override wrote
// (that key or one below it) names the override (file "--set"), not the
// file: the value has no line there. Any other error (another key, another
// file such as a world or map it names) is returned as it is. The last
// override of a key wins, as in apply_overrides.
world::InputError blame_override(const world::InputError& error, const std::vector<Override>& overrides,
                                 const std::string& file);

}  // namespace scenarios
