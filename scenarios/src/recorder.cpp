#include "scenarios/recorder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "run_folder/files.h"
#include "run_folder/summary_json.h"
#include "run_folder/timing_json.h"
#include "run_folder/trajectory_tum.h"

namespace fs = std::filesystem;

namespace scenarios {
namespace {

std::string num(double v, const char* fmt) {
  if (!std::isfinite(v)) return "";
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

std::ofstream open_stream(const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  return out;
}

std::string partial(const std::string& path) { return path + run_folder::kPartialSuffix; }

}  // namespace

RunRecorder::RunRecorder(std::string out_dir, RunInfo info) : out_dir_(std::move(out_dir)), info_(std::move(info)) {
  std::error_code ec;
  fs::create_directories(fs::path(out_dir_) / run_folder::kSnapshotsDir, ec);
  if (ec) throw std::runtime_error(out_dir_ + ": cannot create run folder: " + ec.message());
  metrics_.emplace(partial(out_dir_ + "/" + run_folder::kMetricsCsv));
  events_.emplace(partial(out_dir_ + "/" + run_folder::kEventsCsv));
  for (const auto& name : info_.localizers)
    trajectories_.push_back(
        std::make_unique<std::ofstream>(open_stream(partial(out_dir_ + "/" + run_folder::trajectory_file(name)))));
  rows_.resize(info_.localizers.size());
  write_summary(false, 0.0, {}, {});
}

RunRecorder::~RunRecorder() = default;

std::string RunRecorder::snapshot_path(const std::string& localizer, double t) const {
  return out_dir_ + "/" + run_folder::kSnapshotsDir + "/" + localizer + "_" + num(t, "%08.2f") + ".png";
}

std::string RunRecorder::frame_path(const std::string& camera, double t) const {
  return out_dir_ + "/" + run_folder::kFramesDir + "/" + camera + "_" + num(t, "%08.2f") + ".png";
}

void RunRecorder::add_row(std::size_t i, const MetricsRow& r) {
  metrics_->write(i < info_.localizer_names.size() ? info_.localizer_names[i] : info_.localizers.at(i), r,
                  i < info_.robots.size() ? info_.robots[i] : run_folder::kLoneRobotId);
  *trajectories_.at(i) << run_folder::tum_line(r.t, r.estimate);
  rows_[i].push_back(r);
}

void RunRecorder::add_event(const world::Event& e) {
  events_->write(e);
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
  const auto into_place = [](const std::string& path) { fs::rename(partial(path), path); };
  metrics_->close();
  into_place(out_dir_ + "/" + run_folder::kMetricsCsv);
  events_->close();
  into_place(out_dir_ + "/" + run_folder::kEventsCsv);
  for (std::size_t i = 0; i < trajectories_.size(); ++i) {
    trajectories_[i]->close();
    into_place(out_dir_ + "/" + run_folder::trajectory_file(info_.localizers[i]));
  }
  write_timing(wall_seconds, out, extra);
  write_summary(complete, sim_seconds, out, extra);
  finished_ = true;
  return out;
}

// The profile with the localizers under the run's names.
static RunProfile named(RunProfile p, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < p.localizers.size() && i < names.size(); ++i) p.localizers[i].name = names[i];
  return p;
}

void RunRecorder::write_timing(double wall_s, const std::vector<LocalizerSummary>& s,
                               const std::map<std::string, double>& extra) {
  run_folder::Timing t;
  t.wall_seconds = wall_s;
  if (const auto it = extra.find(run_folder::kRealtimeFactor); it != extra.end()) t.realtime_factor = it->second;
  for (std::size_t i = 0; i < s.size(); ++i)
    t.localizers.push_back({info_.localizers[i], s[i].ms_per_update, s[i].ns_per_particle_beam});
  if (profile_) t.profile = named(*profile_, info_.localizers);
  run_folder::write_timing_json(out_dir_ + "/" + run_folder::kTimingJson, t);
}

void RunRecorder::write_summary(bool complete, double sim_s, const std::vector<LocalizerSummary>& s,
                                const std::map<std::string, double>& extra) {
  run_folder::Summary j;
  j.scenario = info_.scenario;
  j.scenario_file = info_.scenario_file;
  j.seed = info_.seed;
  j.source = info_.source;
  j.version = DSMCL_VERSION_STRING;
  j.sim_seconds = sim_s;
  j.complete = complete;
  j.events = event_counts_;
  // Wall-clock figures differ from run to run: they go to timing.json, so
  // that summary.json is the same bit for bit for the same scenario, seed and binary.
  for (const auto& [k, v] : extra)
    if (k != run_folder::kRealtimeFactor) j.extra_numbers[k] = v;
  for (std::size_t i = 0; i < s.size(); ++i) j.localizers.push_back({info_.localizers[i], s[i], {}});
  // A team's: each robot's localizers under their own names.
  if (info_.team)
    for (std::size_t i = 0; i < s.size() && i < info_.robots.size(); ++i) {
      auto it = std::find_if(j.robots.begin(), j.robots.end(),
                             [&](const run_folder::SummaryRobot& r) { return r.id == info_.robots[i]; });
      if (it == j.robots.end()) it = j.robots.insert(j.robots.end(), {info_.robots[i], {}});
      it->localizers.push_back({info_.localizer_names[i], s[i], {}});
    }
  // Asked for (dsmcl run --profile): wall-clock figures, so this summary.json differs from run to run.
  if (profile_ && profile_in_summary_) j.profile = named(*profile_, info_.localizers);
  run_folder::write_summary_json(out_dir_ + "/" + run_folder::kSummaryJson, j);
}

}  // namespace scenarios
