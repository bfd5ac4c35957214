#include "scenarios/recorder.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "world/atomic_file.h"
#include "world/decimal_text.h"

namespace fs = std::filesystem;

namespace scenarios {
namespace {

std::string num(double v, const char* fmt = "%.6f") {
  if (!std::isfinite(v)) return "";
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

std::string json_num(const std::optional<double>& v) {
  if (!v || !std::isfinite(*v)) return "null";
  char b[64];
  std::snprintf(b, sizeof b, "%.6f", *v);
  return b;
}

std::ofstream open_stream(const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  return out;
}

}  // namespace

std::string json_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", c);
          out += b;
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string tum_line(double t, const world::Pose2& p) {
  std::string line;
  world::append_fixed(line, t, 6);
  line += ' ';
  world::append_fixed(line, p.x, 6);
  line += ' ';
  world::append_fixed(line, p.y, 6);
  line += " 0 0 0 ";
  world::append_fixed(line, std::sin(0.5 * p.theta), 9);
  line += ' ';
  world::append_fixed(line, std::cos(0.5 * p.theta), 9);
  line += '\n';
  return line;
}

RunRecorder::RunRecorder(std::string out_dir, RunInfo info) : out_dir_(std::move(out_dir)), info_(std::move(info)) {
  std::error_code ec;
  fs::create_directories(fs::path(out_dir_) / "snapshots", ec);
  if (ec) throw std::runtime_error(out_dir_ + ": cannot create run folder: " + ec.message());
  metrics_ = open_stream(out_dir_ + "/metrics.csv.partial");
  metrics_ << "t,localizer,true_x,true_y,true_theta,est_x,est_y,est_theta,error_m,error_theta_deg,sample_error_m,"
              "particles,neff,position_sd_m,beams_within_10cm\n";
  metrics_.flush();
  events_ = open_stream(out_dir_ + "/events.csv.partial");
  events_ << "t,kind,source,x,y,detail\n";
  for (const auto& name : info_.localizers)
    trajectories_.push_back(
        std::make_unique<std::ofstream>(open_stream(out_dir_ + "/trajectory_" + name + ".tum.partial")));
  rows_.resize(info_.localizers.size());
  write_summary(false, 0.0, {}, {});
}

RunRecorder::~RunRecorder() = default;

std::string RunRecorder::snapshot_path(const std::string& localizer, double t) const {
  return out_dir_ + "/snapshots/" + localizer + "_" + num(t, "%08.2f") + ".png";
}

std::string RunRecorder::frame_path(const std::string& camera, double t) const {
  return out_dir_ + "/frames/" + camera + "_" + num(t, "%08.2f") + ".png";
}

void RunRecorder::add_row(std::size_t i, const MetricsRow& r) {
  // The row whole, then one write: a killed run leaves whole rows only.
  std::string row;
  const auto field = [&row](double v, int decimals) {
    world::append_fixed(row, v, decimals);
    row += ',';
  };
  field(r.t, 6);
  row += csv_field(info_.localizers.at(i));
  row += ',';
  for (double v : {r.truth.x, r.truth.y, r.truth.theta, r.estimate.x, r.estimate.y, r.estimate.theta, r.error_m})
    field(v, 6);
  field(r.error_theta_deg, 4);
  field(r.sample_error_m, 6);
  row += std::to_string(r.particles);
  row += ',';
  field(r.neff, 2);
  field(r.position_sd_m, 6);
  world::append_fixed(row, r.beams_within_10cm, 4);
  row += '\n';
  metrics_.write(row.data(), static_cast<std::streamsize>(row.size()));
  metrics_.flush();
  *trajectories_.at(i) << tum_line(r.t, r.estimate);
  rows_[i].push_back(r);
}

void RunRecorder::add_event(const world::Event& e) {
  events_ << num(e.stamp) << ',' << csv_field(e.kind) << ',' << csv_field(e.source) << ',' << num(e.x) << ','
          << num(e.y) << ',' << csv_field(e.detail) << '\n';
  if (e.kind == "kidnap") kidnaps_.push_back(e.stamp);
  ++event_counts_[e.kind];
}

void RunRecorder::add_detection(const world::Detection& d, double t) {
  char detail[96];
  std::snprintf(detail, sizeof detail, "u=%.2f v=%.2f sxx=%.5f syy=%.5f", d.pixel.x(), d.pixel.y(), d.covariance(0, 0),
                d.covariance(1, 1));
  add_event({t, "detection", d.camera_id, d.position.x(), d.position.y(), detail});
}

std::vector<LocalizerSummary> RunRecorder::finish(double sim_seconds, double wall_seconds,
                                                  const std::map<std::string, double>& extra,
                                                  const std::vector<LocalizerSummary>& figures, bool complete) {
  std::vector<LocalizerSummary> out;
  std::vector<double> kidnaps = kidnaps_;
  for (double& k : kidnaps) k -= info_.start_stamp;
  for (auto rows : rows_) {
    for (auto& r : rows) r.t -= info_.start_stamp;
    out.push_back(summarize(rows, kidnaps));
    if (out.size() <= figures.size()) {
      const LocalizerSummary& f = figures[out.size() - 1];
      out.back().ms_per_update = f.ms_per_update;
      out.back().ns_per_particle_beam = f.ns_per_particle_beam;
      out.back().beams_within_10cm = f.beams_within_10cm;
      out.back().beams_within_10cm_whole_run = f.beams_within_10cm_whole_run;
      out.back().confident_from_s = f.confident_from_s;
      out.back().detections_applied = f.detections_applied;
      out.back().negative_frames_applied = f.negative_frames_applied;
      out.back().first_detection_s = f.first_detection_s;
      out.back().detection_resets = f.detection_resets;
    }
  }
  // Every stream under its final name (an interrupted run's too: they hold
  // all it recorded); summary.json last, so "complete" is true only when all is there.
  metrics_.close();
  fs::rename(out_dir_ + "/metrics.csv.partial", out_dir_ + "/metrics.csv");
  events_.close();
  fs::rename(out_dir_ + "/events.csv.partial", out_dir_ + "/events.csv");
  for (std::size_t i = 0; i < trajectories_.size(); ++i) {
    trajectories_[i]->close();
    const std::string base = out_dir_ + "/trajectory_" + info_.localizers[i] + ".tum";
    fs::rename(base + ".partial", base);
  }
  write_timing(wall_seconds, out, extra);
  write_summary(complete, sim_seconds, out, extra);
  finished_ = true;
  return out;
}

// {"setup_s": ..., "localizers": {"<name>": {"setup_s", "update_s"}}, ..., "total_s"}
static std::string profile_json(const RunProfile& p, const std::vector<std::string>& names, const std::string& indent) {
  std::ostringstream j;
  j << "{\"setup_s\": " << json_num(p.setup_s) << ", \"simulation_s\": " << json_num(p.simulation_s)
    << ", \"rendering_s\": " << json_num(p.rendering_s) << ", \"detection_s\": " << json_num(p.detection_s)
    << ", \"localizers\": {";
  for (std::size_t i = 0; i < p.localizers.size(); ++i)
    j << (i ? "," : "") << "\n" << indent << "  \"" << json_escape(i < names.size() ? names[i] : p.localizers[i].name)
      << "\": {\"setup_s\": " << json_num(p.localizers[i].setup_s) << ", \"update_s\": " << json_num(p.localizers[i].update_s)
      << "}";
  j << (p.localizers.empty() ? "}" : "\n" + indent + "}") << ", \"bookkeeping_s\": " << json_num(p.bookkeeping_s)
    << ", \"writing_s\": " << json_num(p.writing_s) << ", \"total_s\": " << json_num(p.total_s) << "}";
  return j.str();
}

// Wall-clock figures differ from run to run: they go to timing.json, so that
// summary.json is the same bit for bit for the same scenario, seed and binary.
static bool is_timing_number(const std::string& key) { return key == "realtime_factor"; }

void RunRecorder::write_timing(double wall_s, const std::vector<LocalizerSummary>& s,
                               const std::map<std::string, double>& extra) {
  std::ostringstream j;
  j << "{\n  \"wall_seconds\": " << json_num(wall_s);
  for (const auto& [k, v] : extra)
    if (is_timing_number(k)) j << ",\n  \"" << json_escape(k) << "\": " << json_num(v);
  if (profile_) j << ",\n  \"setup_seconds\": " << json_num(profile_->setup_s);
  j << ",\n  \"localizers\": {";
  for (std::size_t i = 0; i < s.size(); ++i) {
    j << (i ? "," : "") << "\n    \"" << json_escape(info_.localizers[i]) << "\": {\"ms_per_update\": "
      << json_num(s[i].ms_per_update) << ", \"ns_per_particle_beam\": " << json_num(s[i].ns_per_particle_beam);
    if (profile_ && i < profile_->localizers.size()) j << ", \"setup_seconds\": " << json_num(profile_->localizers[i].setup_s);
    j << "}";
  }
  j << (s.empty() ? "}" : "\n  }");
  if (profile_) j << ",\n  \"profile\": " << profile_json(*profile_, info_.localizers, "  ");
  j << "\n}\n";
  world::write_file_atomically(out_dir_ + "/timing.json", j.str());
}

void RunRecorder::write_summary(bool complete, double sim_s, const std::vector<LocalizerSummary>& s,
                                const std::map<std::string, double>& extra) {
  std::ostringstream j;
  j << "{\n  \"scenario\": \"" << json_escape(info_.scenario) << "\",\n  \"scenario_file\": \""
    << json_escape(info_.scenario_file) << "\",\n  \"seed\": " << info_.seed << ",\n  \"source\": \""
    << json_escape(info_.source) << "\",\n  \"version\": \"" << DSMCL_VERSION_STRING << "\",\n  \"sim_seconds\": "
    << json_num(sim_s) << ",\n  \"complete\": " << (complete ? "true" : "false") << ",\n  \"events\": {";
  bool first = true;
  for (const auto& [k, v] : event_counts_) j << (first ? "" : ", ") << "\"" << json_escape(k) << "\": " << v, first = false;
  j << "},\n";
  for (const auto& [k, v] : extra)
    if (!is_timing_number(k)) j << "  \"" << json_escape(k) << "\": " << json_num(v) << ",\n";
  j << "  \"localizers\": {";
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto& x = s[i];
    j << (i ? "," : "") << "\n    \"" << json_escape(info_.localizers[i]) << "\": {\"converged_at_s\": "
      << json_num(x.converged_at_s) << ", \"final_error_m\": " << json_num(x.final_error_m)
      << ", \"rmse_after_convergence_m\": " << json_num(x.rmse_after_convergence_m)
      << ", \"heading_rmse_after_convergence_deg\": " << json_num(x.heading_rmse_after_convergence_deg)
      << ", \"mean_particles\": " << json_num(x.mean_particles) << ", \"confident_from_s\": " << json_num(x.confident_from_s)
      << ", \"beams_within_10cm\": " << json_num(x.beams_within_10cm)
      << ", \"beams_within_10cm_whole_run\": " << json_num(x.beams_within_10cm_whole_run)
      << ", \"detections_applied\": " << x.detections_applied
      << ", \"negative_frames_applied\": " << x.negative_frames_applied
      << ", \"first_detection_s\": " << json_num(x.first_detection_s)
      << ", \"detection_resets\": " << x.detection_resets << ", \"recoveries\": [";
    for (std::size_t k = 0; k < x.recoveries.size(); ++k) {
      const auto& r = x.recoveries[k];
      j << (k ? ", " : "") << "{\"kidnap_at_s\": " << json_num(r.kidnap_at_s)
        << ", \"recovered_at_s\": " << json_num(r.recovered_at_s) << ", \"recovery_time_s\": "
        << json_num(r.recovered_at_s ? std::optional<double>(*r.recovered_at_s - r.kidnap_at_s) : std::nullopt)
        << "}";
    }
    j << "]}";
  }
  j << (s.empty() ? "}" : "\n  }");
  // Asked for (dsmcl run --profile): wall-clock figures, so this summary.json differs from run to run.
  if (profile_ && profile_in_summary_) j << ",\n  \"profile\": " << profile_json(*profile_, info_.localizers, "  ");
  j << "\n}\n";
  world::write_file_atomically(out_dir_ + "/summary.json", j.str());
}

}  // namespace scenarios
