#pragma once
// Generators by name with their parameters from YAML, shared by the scenario
// loader (`world: {generator: office, params: {...}}`) and `dsmcl world
// --generator office --param width=30`.

#include <string>
#include <vector>

#include "world/geometry.h"
#include "world/yaml_reader.h"

namespace world {

// "office", "corridor", "symmetric_corridor".
std::vector<std::string> generator_names();

// `params` may be null (all defaults). Unknown generator names, unknown
// parameter keys and invalid values throw InputError at the offending node;
// `where` is the node naming the generator, for the unknown-name message.
WorldGeometry generate_world(const std::string& generator, const YamlNode* params, const YamlNode& where);

}  // namespace world
