#include "run_folder/timing_json.h"

#include <sstream>

#include "json_reader.h"
#include "profile_json.h"
#include "run_folder/text.h"
#include "world/atomic_file.h"

namespace run_folder {

std::string timing_json(const Timing& t) {
  std::ostringstream j;
  j << "{\n  \"wall_seconds\": " << json_number(t.wall_seconds);
  if (t.realtime_factor) j << ",\n  \"" << kRealtimeFactor << "\": " << json_number(t.realtime_factor);
  if (t.profile) j << ",\n  \"setup_seconds\": " << json_number(t.profile->setup_s);
  j << ",\n  \"localizers\": {";
  for (std::size_t i = 0; i < t.localizers.size(); ++i) {
    const TimingLocalizer& l = t.localizers[i];
    j << (i ? "," : "") << "\n    \"" << json_escape(l.name) << "\": {\"ms_per_update\": " << json_number(l.ms_per_update)
      << ", \"ns_per_particle_beam\": " << json_number(l.ns_per_particle_beam);
    if (t.profile && i < t.profile->localizers.size())
      j << ", \"setup_seconds\": " << json_number(t.profile->localizers[i].setup_s);
    j << "}";
  }
  j << (t.localizers.empty() ? "}" : "\n  }");
  if (t.profile) j << ",\n  \"profile\": " << detail::profile_json(*t.profile, "  ");
  j << "\n}\n";
  return j.str();
}

void write_timing_json(const std::string& path, const Timing& t) { world::write_file_atomically(path, timing_json(t)); }

Timing read_timing_json(const std::string& path) {
  const detail::JsonValue doc = detail::read_json_file(path);
  const detail::JsonField root(&doc, path, "", 1);
  root.object();
  Timing t;
  if (!root["wall_seconds"].present()) root["wall_seconds"].fail("expected this key");
  t.wall_seconds = root["wall_seconds"].number_or_nan();
  t.realtime_factor = root[kRealtimeFactor].optional_number();
  const detail::JsonField locs = root["localizers"];
  for (const auto& [name, v] : locs.object().members) {
    const detail::JsonField l = locs[name];
    l.object();
    t.localizers.push_back({name, l["ms_per_update"].optional_number(), l["ns_per_particle_beam"].optional_number()});
  }
  if (root["profile"].present()) t.profile = detail::read_profile(root["profile"]);
  return t;
}

}  // namespace run_folder
