#include "run_folder/summary_json.h"

#include <sstream>

#include "json_reader.h"
#include "profile_json.h"
#include "run_folder/text.h"
#include "world/atomic_file.h"

namespace run_folder {

const SummaryLocalizer* Summary::localizer(const std::string& name) const {
  for (const SummaryLocalizer& l : localizers)
    if (l.name == name) return &l;
  return nullptr;
}

namespace {

// {"<name>": {figures}, ...}, one localizer a line indented by `indent` plus two spaces.
void write_localizers(std::ostringstream& j, const std::vector<SummaryLocalizer>& localizers,
                      const std::string& indent) {
  j << "{";
  for (std::size_t i = 0; i < localizers.size(); ++i) {
    const LocalizerSummary& x = localizers[i].figures;
    j << (i ? "," : "") << "\n" << indent << "  \"" << json_escape(localizers[i].name) << "\": {\"converged_at_s\": "
      << json_number(x.converged_at_s) << ", \"final_error_m\": " << json_number(x.final_error_m)
      << ", \"rmse_after_convergence_m\": " << json_number(x.rmse_after_convergence_m)
      << ", \"heading_rmse_after_convergence_deg\": " << json_number(x.heading_rmse_after_convergence_deg)
      << ", \"mean_particles\": " << json_number(x.mean_particles)
      << ", \"confident_from_s\": " << json_number(x.confident_from_s)
      << ", \"beams_within_10cm\": " << json_number(x.beams_within_10cm)
      << ", \"beams_within_10cm_whole_run\": " << json_number(x.beams_within_10cm_whole_run)
      << ", \"detections_applied\": " << x.detections_applied
      << ", \"negative_frames_applied\": " << x.negative_frames_applied
      << ", \"first_detection_s\": " << json_number(x.first_detection_s)
      << ", \"detection_resets\": " << x.detection_resets << ", \"recoveries\": [";
    for (std::size_t k = 0; k < x.recoveries.size(); ++k) {
      const Recovery& r = x.recoveries[k];
      j << (k ? ", " : "") << "{\"kidnap_at_s\": " << json_number(r.kidnap_at_s)
        << ", \"recovered_at_s\": " << json_number(r.recovered_at_s) << ", \"recovery_time_s\": "
        << json_number(r.recovered_at_s ? std::optional<double>(*r.recovered_at_s - r.kidnap_at_s) : std::nullopt)
        << "}";
    }
    j << "]}";
  }
  j << (localizers.empty() ? "}" : "\n" + indent + "}");
}

}  // namespace

std::string summary_json(const Summary& s) {
  std::ostringstream j;
  j << "{\n  \"scenario\": \"" << json_escape(s.scenario) << "\",\n  \"scenario_file\": \""
    << json_escape(s.scenario_file) << "\",\n  \"seed\": " << s.seed << ",\n  \"source\": \""
    << json_escape(s.source) << "\",\n  \"version\": \"" << json_escape(s.version) << "\",\n  \"sim_seconds\": "
    << json_number(s.sim_seconds) << ",\n  \"complete\": " << (s.complete ? "true" : "false") << ",\n  \"events\": {";
  bool first = true;
  for (const auto& [k, v] : s.events) j << (first ? "" : ", ") << "\"" << json_escape(k) << "\": " << v, first = false;
  j << "},\n";
  for (const auto& [k, v] : s.extra_numbers) j << "  \"" << json_escape(k) << "\": " << json_number(v) << ",\n";
  j << "  \"localizers\": ";
  write_localizers(j, s.localizers, "  ");
  if (!s.robots.empty()) {
    j << ",\n  \"robots\": {";
    for (std::size_t r = 0; r < s.robots.size(); ++r) {
      j << (r ? "," : "") << "\n    \"" << json_escape(s.robots[r].id) << "\": {\"localizers\": ";
      write_localizers(j, s.robots[r].localizers, "      ");
      j << "}";
    }
    j << "\n  }";
  }
  if (s.profile) j << ",\n  \"profile\": " << detail::profile_json(*s.profile, "  ");
  j << "\n}\n";
  return j.str();
}

void write_summary_json(const std::string& path, const Summary& s) { world::write_file_atomically(path, summary_json(s)); }

namespace {

using detail::JsonField;

std::size_t count(const JsonField& f) { return f.present() ? static_cast<std::size_t>(f.whole_number()) : 0; }

LocalizerSummary read_figures(const JsonField& f, std::vector<std::optional<double>>& recovery_times) {
  f.object();
  LocalizerSummary x;
  x.converged_at_s = f["converged_at_s"].optional_number();
  x.final_error_m = f["final_error_m"].number_or_nan();
  x.rmse_after_convergence_m = f["rmse_after_convergence_m"].optional_number();
  x.heading_rmse_after_convergence_deg = f["heading_rmse_after_convergence_deg"].optional_number();
  x.mean_particles = f["mean_particles"].number_or_nan();
  x.confident_from_s = f["confident_from_s"].optional_number();
  x.beams_within_10cm = f["beams_within_10cm"].optional_number();
  x.beams_within_10cm_whole_run = f["beams_within_10cm_whole_run"].optional_number();
  x.detections_applied = count(f["detections_applied"]);
  x.negative_frames_applied = count(f["negative_frames_applied"]);
  x.first_detection_s = f["first_detection_s"].optional_number();
  x.detection_resets = count(f["detection_resets"]);
  if (const JsonField rec = f["recoveries"]; rec.present()) {
    const std::size_t n = rec.array().items.size();
    for (std::size_t k = 0; k < n; ++k) {
      const JsonField one = rec.item(k);
      one.object();
      x.recoveries.push_back({one["kidnap_at_s"].number_or_nan(), one["recovered_at_s"].optional_number()});
      recovery_times.push_back(one["recovery_time_s"].optional_number());
    }
  }
  return x;
}

std::vector<SummaryLocalizer> read_localizers(const JsonField& locs) {
  std::vector<SummaryLocalizer> out;
  for (const auto& [name, l] : locs.object().members) {
    SummaryLocalizer sl;
    sl.name = name;
    sl.figures = read_figures(locs[name], sl.recovery_times_s);
    out.push_back(std::move(sl));
  }
  return out;
}

}  // namespace

Summary read_summary_json(const std::string& path) {
  const detail::JsonValue doc = detail::read_json_file(path);
  const JsonField root(&doc, path, "", 1);
  root.object();
  Summary s;
  const auto required = [&](const char* key) {
    const JsonField f = root[key];
    if (!f.present()) f.fail("expected this key");
    return f;
  };
  s.scenario = required("scenario").string();
  s.seed = required("seed").whole_number();
  s.complete = required("complete").boolean();
  const JsonField locs = required("localizers");
  for (const auto& [key, v] : doc.members) {
    const JsonField f = root[key];
    if (key == "scenario" || key == "seed" || key == "complete") continue;
    if (key == "scenario_file") s.scenario_file = f.string();
    else if (key == "source") s.source = f.string();
    else if (key == "version") s.version = f.string();
    else if (key == "sim_seconds") s.sim_seconds = f.number_or_nan();
    else if (key == "events")
      for (const auto& [kind, n] : f.object().members) s.events[kind] = static_cast<int>(f[kind].whole_number());
    else if (key == "localizers")
      s.localizers = read_localizers(locs);
    else if (key == "robots")
      for (const auto& [id, r] : f.object().members) {
        const JsonField robot = f[id];
        robot.object();
        s.robots.push_back({id, read_localizers(robot["localizers"])});
      }
    else if (key == "profile") s.profile = detail::read_profile(f);
    else if (v.kind == detail::JsonValue::Kind::number || v.kind == detail::JsonValue::Kind::null)
      s.extra_numbers[key] = f.number_or_nan();
    else f.fail("expected a number (a figure the schema does not name) or null");
  }
  return s;
}

bool summary_complete(const std::string& path) {
  try {
    const detail::JsonValue doc = detail::read_json_file(path);
    const detail::JsonValue* c = doc.kind == detail::JsonValue::Kind::object ? doc.find("complete") : nullptr;
    return c && c->kind == detail::JsonValue::Kind::boolean && c->boolean;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace run_folder
