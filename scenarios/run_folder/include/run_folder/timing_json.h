#pragma once
// timing.json: the run's wall-clock figures, which differ from run to run
// (summary.json holds none, so that it is the same bytes for the same
// scenario, seed and binary).
//   {"wall_seconds", "realtime_factor" (when known), "setup_seconds" (with
//    a profile), "localizers": {name: {"ms_per_update",
//    "ns_per_particle_beam", "setup_seconds" (with a profile)}},
//    "profile" (profile.h)}
// Numbers "%.6f", null for none; written atomically as summary.json.

#include <optional>
#include <string>
#include <vector>

#include "run_folder/profile.h"

namespace run_folder {

// The runner's figure that is a wall-clock one: it goes to timing.json,
// not summary.json.
inline constexpr const char* kRealtimeFactor = "realtime_factor";

struct TimingLocalizer {
  std::string name;
  std::optional<double> ms_per_update;         // wall ms per filter update
  std::optional<double> ns_per_particle_beam;  // wall ns per particle per beam used
};

struct Timing {
  double wall_seconds = 0.0;               // the run's, setup included
  std::optional<double> realtime_factor;   // simulated (or log) seconds per wall second
  std::vector<TimingLocalizer> localizers;  // in the scenario's order
  // Where the time went. The top-level "setup_seconds" and each localizer's
  // are written from it (profile.setup_s, profile.localizers[i].setup_s).
  std::optional<RunProfile> profile;
};

std::string timing_json(const Timing& timing);
// Writes it to `path` atomically; throws std::runtime_error naming the path.
void write_timing_json(const std::string& path, const Timing& timing);

// Reads timing.json: wall_seconds and localizers are required, the rest may
// be absent. Throws world::InputError naming the file, line, key and what
// was expected.
Timing read_timing_json(const std::string& path);

}  // namespace run_folder
