#include "scenarios/runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>

#include "scenarios/camera_pipeline.h"
#include "scenarios/recorder.h"
#include "scenarios/snapshot.h"
#include "sim/seeding.h"
#include "sim/simulator.h"
#include "world/atomic_file.h"
#include "world/distance_field.h"
#include "world/input_error.h"

namespace fs = std::filesystem;

namespace scenarios {

void check_out_dir(const RunOptions& o) {
  if (o.out_dir.empty()) throw world::InputError("--out", 0, "", "expected a run folder");
  std::error_code ec;
  if (fs::exists(o.out_dir, ec) && !fs::is_empty(o.out_dir, ec)) {
    if (!o.overwrite)
      throw world::InputError(o.out_dir, 0, "", "run folder exists and is not empty (use --overwrite or another --out)");
    if (!fs::exists(fs::path(o.out_dir) / "summary.json"))
      throw world::InputError(o.out_dir, 0, "", "folder is not empty and is not a run folder: not overwriting it");
  }
}

namespace {

void prepare_out_dir(const RunOptions& o) {
  check_out_dir(o);
  std::error_code ec;
  if (fs::exists(o.out_dir, ec) && !fs::is_empty(o.out_dir, ec)) fs::remove_all(o.out_dir, ec);
}

struct LocalizerState {
  std::string name;
  std::unique_ptr<localization::Mcl> mcl;
  std::vector<Eigen::Vector2d> path;
  double update_seconds = 0.0;
  std::size_t updates = 0;
  double particle_beams = 0.0;
  // Per scan: time from the start, beams within 10 cm at the estimate, confident.
  std::vector<double> fit_t, fit;
  std::vector<bool> confident;
};

// Position standard deviation of a confident estimate (FitFigures).
constexpr double kConfidentStdM = 0.3;

// The run loop; `cameras` (may be null) turns frames into detections and
// supplies the cameras' views for the snapshots.
RunResult run_stream(sim::MeasurementSource& source, const Scenario& sc, const RunOptions& opt,
                     CameraPipeline* cameras) {
  prepare_out_dir(opt);
  const auto wall_start = std::chrono::steady_clock::now();
  std::vector<LocalizerState> locs;
  RunInfo info{sc.name, sc.file, sc.seed, source.description(), {}, 0.0};
  for (const auto& spec : sc.localizers) {
    LocalizerState st;
    st.name = spec.name;
    st.mcl = std::make_unique<localization::Mcl>(spec.config, sc.map, sim::derive_seed(sc.seed, "localizer:" + spec.name));
    if (spec.init.mode == InitSpec::Mode::kGlobal) {
      st.mcl->initialize_global();
    } else {
      const Eigen::Vector3d var = spec.init.sigma.cwiseProduct(spec.init.sigma);
      st.mcl->initialize_gaussian(spec.init.pose, var.asDiagonal());
    }
    info.localizers.push_back(spec.name);
    locs.push_back(std::move(st));
  }
  RunRecorder rec(opt.out_dir, info);
  const world::DistanceField fit_field(*sc.map, 1.0);

  std::vector<double> snap_times = sc.outputs.snapshot_times;
  snap_times.insert(snap_times.end(), opt.snapshot_times.begin(), opt.snapshot_times.end());
  const double end_s = opt.stop_at_s >= 0 ? opt.stop_at_s : sc.duration_s;
  if (sc.outputs.snapshot_interval_s > 0)
    for (double t = 0.0; t <= end_s + 1e-9; t += sc.outputs.snapshot_interval_s) snap_times.push_back(t);
  std::sort(snap_times.begin(), snap_times.end());
  std::size_t next_snap = 0;
  const bool frames = sc.outputs.frames || opt.write_frames;
  if (frames) fs::create_directories(fs::path(opt.out_dir) / "frames");

  world::Pose2 truth;
  bool have_truth = false;
  std::vector<Eigen::Vector2d> true_path;
  std::deque<world::Detection> recent_detections;
  auto record_detection = [&](const world::Detection& d, double stamp) {
    rec.add_detection(d, stamp);
    recent_detections.push_back(d);
    while (!recent_detections.empty() && recent_detections.front().stamp < stamp - 2.0) recent_detections.pop_front();
  };
  RunResult result;
  result.out_dir = opt.out_dir;
  result.localizers = info.localizers;
  double last_stamp = 0.0, next_progress = 0.0;
  bool first = true;

  while (auto m = source.next()) {
    const double stamp = world::stamp_of(*m);
    if (first) {
      info.start_stamp = stamp;
      rec.set_start_stamp(stamp);
      first = false;
    }
    // Snapshot, progress and stop times count from the first stamp (a log's are epoch seconds).
    const double rel = stamp - info.start_stamp;
    if (rel > end_s + 1e-9 && opt.stop_at_s >= 0) break;
    last_stamp = stamp;
    if (auto* gt = std::get_if<world::GroundTruth>(&*m)) {
      truth = gt->pose;
      have_truth = true;
    } else if (auto* od = std::get_if<world::OdometryReading>(&*m)) {
      for (auto& l : locs) l.mcl->on_odometry(*od);
    } else if (auto* ev = std::get_if<world::Event>(&*m)) {
      rec.add_event(*ev);
      if (cameras) cameras->on_event(*ev);
    } else if (auto* det = std::get_if<world::Detection>(&*m)) {
      // An analytic camera's pixel goes through the camera's model like a frame's.
      const auto d = cameras ? cameras->to_detection(det->camera_id, {det->pixel, 0.0, 1.0}, det->stamp) : *det;
      if (d) record_detection(*d, stamp);
    } else if (auto* fr = std::get_if<world::CameraFrame>(&*m)) {
      if (frames) world::write_image_atomically(rec.frame_path(fr->camera_id, stamp), fr->image);
      if (cameras)
        if (auto d = cameras->detect(*fr)) record_detection(*d, stamp);
    } else if (auto* scan = std::get_if<world::LaserScan>(&*m)) {
      ++result.laser_scans;
      if (have_truth) true_path.push_back(truth.translation());
      const bool snap = next_snap < snap_times.size() && rel + 1e-9 >= snap_times[next_snap];
      for (std::size_t i = 0; i < locs.size(); ++i) {
        auto& l = locs[i];
        const auto t0 = std::chrono::steady_clock::now();
        if (l.mcl->on_laser(*scan)) {
          l.update_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          ++l.updates;
          // Particles after the update (it resamples first, and KLD may change
          // the count) times the beams the model weighed (invalid and
          // max-range readings cost nothing).
          l.particle_beams += static_cast<double>(l.mcl->size()) * static_cast<double>(l.mcl->last_beam_count());
        }
        const localization::Estimate est = l.mcl->estimate();
        // At every scan, so the figure can be taken after convergence and over
        // the whole run; confident: position standard deviation below 0.3 m.
        l.fit_t.push_back(rel);
        const double fit = beams_within_10cm(fit_field, *scan, est.pose);
        const double position_sd = std::sqrt(est.covariance(0, 0) + est.covariance(1, 1));
        l.fit.push_back(fit);
        l.confident.push_back(position_sd < kConfidentStdM);
        l.path.push_back(est.pose.translation());
        MetricsRow row;
        row.t = stamp;
        row.truth = truth;
        if (!have_truth) row.truth.x = row.truth.y = row.truth.theta = NAN;  // written as empty fields
        row.estimate = est.pose;
        row.error_m = have_truth ? (est.pose.translation() - truth.translation()).norm() : NAN;
        row.error_theta_deg = have_truth ? std::abs(world::angle_difference(est.pose.theta, truth.theta)) * 180.0 / M_PI : NAN;
        row.sample_error_m = have_truth ? l.mcl->mean_sample_distance(truth.translation()) : NAN;
        row.particles = l.mcl->size();
        row.neff = l.mcl->effective_sample_size();
        row.position_sd_m = position_sd;
        row.beams_within_10cm = fit;
        rec.add_row(i, row);
        if (snap) {
          SnapshotInput in;
          in.t = rel;
          in.title = sc.name + " / " + l.name;
          in.map = sc.map.get();
          in.geometry = &sc.geometry;
          const auto& xs = l.mcl->xs();
          const auto& ys = l.mcl->ys();
          in.particles.reserve(xs.size());
          for (std::size_t k = 0; k < xs.size(); ++k) in.particles.emplace_back(xs[k], ys[k]);
          in.weights = l.mcl->weights();
          in.has_truth = have_truth;
          in.truth = truth;
          in.estimate = est.pose;
          in.estimate_covariance = est.covariance.topLeftCorner<2, 2>();
          in.scan = scan;
          in.true_path = true_path;
          in.estimated_path = l.path;
          in.detections.assign(recent_detections.begin(), recent_detections.end());
          if (cameras) in.cameras = cameras->views();
          world::write_image_atomically(rec.snapshot_path(l.name, rel), draw_snapshot(in, sc.outputs.pixels_per_metre));
        }
      }
      if (snap)
        while (next_snap < snap_times.size() && rel + 1e-9 >= snap_times[next_snap]) ++next_snap;
      if (opt.progress && rel >= next_progress) {
        std::fprintf(stderr, "\r  t = %6.1f / %.1f s", rel, end_s);
        for (std::size_t i = 0; i < locs.size(); ++i) {
          const MetricsRow& last = rec.rows(i).back();
          // Without a reference pose (a bag), the scan's fit to the map instead of the error.
          if (have_truth)
            std::fprintf(stderr, "   %s: %.2f m, %zu particles", locs[i].name.c_str(), last.error_m, locs[i].mcl->size());
          else
            std::fprintf(stderr, "   %s: %.0f%% of beams fit, %zu particles", locs[i].name.c_str(),
                         100.0 * last.beams_within_10cm, locs[i].mcl->size());
        }
        std::fflush(stderr);
        next_progress = rel + std::max(1.0, 0.05 * end_s);
      }
    }
  }
  if (opt.progress) std::fprintf(stderr, "\n");
  result.sim_seconds = last_stamp - info.start_stamp;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  std::vector<LocalizerSummary> figures(locs.size());
  for (std::size_t i = 0; i < locs.size(); ++i) {
    const auto& l = locs[i];
    if (l.updates > 0) figures[i].ms_per_update = 1e3 * l.update_seconds / l.updates;
    if (l.particle_beams > 0) figures[i].ns_per_particle_beam = 1e9 * l.update_seconds / l.particle_beams;
    const FitFigures fit = summarize_fit(l.fit_t, l.fit, l.confident);
    figures[i].beams_within_10cm = fit.after_convergence;
    figures[i].beams_within_10cm_whole_run = fit.whole_run;
    figures[i].confident_from_s = fit.confident_from_s;
  }
  std::map<std::string, double> numbers = opt.summary_numbers;
  numbers["realtime_factor"] = result.sim_seconds / std::max(result.wall_seconds, 1e-9);
  result.summaries = rec.finish(result.sim_seconds, result.wall_seconds, numbers, figures);
  return result;
}

}  // namespace

RunResult run_source(sim::MeasurementSource& source, const Scenario& sc, const RunOptions& opt) {
  return run_stream(source, sc, opt, nullptr);
}

RunResult run_scenario(const Scenario& sc, const RunOptions& opt) {
  sim::Simulator simulator(sc.sim);
  // Built before the run (renderer, detector training: a few tenths of a second per camera).
  CameraPipeline cameras(sc);
  cameras.attach(simulator);
  return run_stream(simulator, sc, opt, &cameras);
}

}  // namespace scenarios
