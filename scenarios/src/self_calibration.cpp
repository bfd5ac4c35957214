#include "scenarios/self_calibration.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <set>
#include <cstdio>
#include <stdexcept>

#include "cameras/detection_model.h"
#include "cameras/visibility.h"
#include "scenarios/camera_pipeline.h"
#include "sim/calibration_drive.h"
#include "sim/camera_sensors.h"
#include "sim/path_planner.h"
#include "sim/seeding.h"
#include "sim/simulator.h"
#include "world/distance_field.h"
#include "world/input_error.h"

namespace scenarios {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<const sim::CameraConfig*> chosen_cameras(const Scenario& sc, const std::vector<std::string>& ids) {
  std::vector<const sim::CameraConfig*> out;
  std::string known;
  for (const auto& c : sc.cameras) known += (known.empty() ? "" : ", ") + c.id;
  if (sc.cameras.empty()) throw world::InputError(sc.file, 0, "cameras", "expected at least one camera to calibrate");
  if (ids.empty())
    for (const auto& c : sc.cameras) out.push_back(&c);
  for (const auto& id : ids) {
    const auto it = std::find_if(sc.cameras.begin(), sc.cameras.end(), [&](const auto& c) { return c.id == id; });
    if (it == sc.cameras.end())
      throw world::InputError(sc.file, 0, "--camera", "expected a camera of the scenario (" + known + "), got '" + id + "'");
    if (std::find(out.begin(), out.end(), &*it) == out.end()) out.push_back(&*it);
  }
  return out;
}

}  // namespace

localization::MclConfig calibration_tracking_config(localization::MclConfig config) {
  // Random-sample recovery is for a robot that may have been moved; here the
  // start is known and nobody moves it, and in a building of look-alike
  // corridor ends an injected sample can win at the mirror place while the
  // filter stays confident (seen on office_cameras: 12 m jumps at 0.08 m
  // spread), which would give the camera pairs from the wrong end.
  config.recovery.alpha_slow = 0.0;
  config.recovery.alpha_fast = 0.0;
  config.recovery.random_fraction = 0.0;
  return config;
}

namespace {

// The robot tracks from its known start, as in the paper: a tight Gaussian.
std::unique_ptr<localization::Mcl> tracking_localizer(const Scenario& sc) {
  if (sc.localizers.empty()) throw world::InputError(sc.file, 0, "localizers", "expected a localizer for the estimate");
  auto mcl = std::make_unique<localization::Mcl>(calibration_tracking_config(sc.localizers.front().config), sc.map,
                                                 sim::derive_seed(sc.seed, "calibration-localizer"));
  const Eigen::Vector3d sigma(0.05, 0.05, 0.02);
  mcl->initialize_gaussian(sc.sim.robot.start, sigma.cwiseProduct(sigma).asDiagonal());
  return mcl;
}

// On a terminal one line redrawn in place; otherwise one line each time.
void print_progress(double t, const CalibrationCollector& c) {
  const bool tty = ::isatty(STDERR_FILENO);
  std::fprintf(stderr, "%s  t = %6.1f s", tty ? "\r" : "", t);
  for (const auto& cam : c.cameras())
    std::fprintf(stderr, "   %s: %zu pairs", cam.camera.c_str(), cam.collector.pairs().size());
  std::fprintf(stderr, "%s", tty ? "" : "\n");
  std::fflush(stderr);
}

// A frame's outcome as a log's camera line (CAMDET, or CAMNODET without a marker).
sim::PixelDetection pixel_detection(const std::string& camera, double stamp,
                                    const std::optional<cameras::MarkerDetection>& marker) {
  sim::PixelDetection p;
  p.stamp = stamp;
  p.camera_id = camera;
  p.detected = marker.has_value();
  if (marker) {
    p.u = marker->centre.x();
    p.v = marker->centre.y();
    p.size_px = marker->size_px > 0.0 ? marker->size_px : 1.0;  // analytic cameras report none
    p.confidence = marker->confidence;
  }
  return p;
}

Collection finish(CalibrationCollector& collector, Collection out, Clock::time_point start) {
  collector.finish();
  out.cameras = collector.cameras();
  out.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

}  // namespace

Collection collect_from_simulation(const Scenario& sc, const std::vector<std::string>& camera_ids,
                                   const SelfCalibrationOptions& opt, sim::CarmenLogWriter* record) {
  const auto start = Clock::now();
  const std::vector<const sim::CameraConfig*> chosen = chosen_cameras(sc, camera_ids);
  sim::SimulatorConfig config = sc.sim;
  config.duration_s = opt.max_duration_s;
  // The calibration drive is its own experiment: the scenario's events (a
  // kidnap, a camera switched off) would break the known pose or hide the robot.
  config.events.clear();
  sim::Simulator simulator(config);
  CameraPipeline pipeline(sc);
  pipeline.attach(simulator);

  CollectorParams params = opt.collector;
  params.marker_height = sim::robot_appearance(sc.sim.robot).marker_height();
  const double clearance = sim::planning_clearance(sc.sim.robot);
  const world::DistanceField field(*sc.map, std::max(2.0, 2.0 * clearance));
  std::vector<sim::CameraRoute> routes;
  std::vector<std::string> ids;
  Collection out;
  sim::CoverageParams coverage;
  coverage.clearance = clearance;
  // Enough sweep for the target: pairs are kept 0.2 m apart along the path,
  // and the turns and the region's edges (marker partly out of view) lose some.
  coverage.min_sweep_length =
      2.0 * static_cast<double>(params.pairs.target_pairs) * std::max(params.pairs.min_spacing_m, 0.05);
  for (const sim::CameraConfig* c : chosen) {
    routes.push_back(sim::camera_route(*c, sc.geometry, params.marker_height, *sc.map, field, coverage));
    ids.push_back(c->id);
    out.image_sizes[c->id] = {c->intrinsics.width, c->intrinsics.height};
  }
  out.marker_height = params.marker_height;
  sim::ControllerConfig driving = sc.sim.controller;
  driving.speed = opt.speed;
  auto owned = std::make_unique<sim::CalibrationDrive>(*sc.map, sc.sim.robot, driving, routes, clearance);
  sim::CalibrationDrive& drive = *owned;
  simulator.set_controller(std::move(owned));

  CalibrationCollector collector(
      ids, params, params.pose_source == PoseSource::kEstimate ? tracking_localizer(sc) : nullptr);
  double next_progress = 0.0;
  std::set<std::string> finished;
  while (auto m = simulator.next()) {
    if (drive.done()) break;  // also when the last legs were skipped or ended out of any camera's view
    collector.on_measurement(*m);
    if (record) record->write(*m);
    if (const auto* frame = std::get_if<world::CameraFrame>(&*m)) {
      const auto marker = pipeline.find_marker(*frame);
      if (marker) collector.on_pixel(frame->camera_id, frame->stamp, marker->centre);
      if (record) record->write_detection(pixel_detection(frame->camera_id, frame->stamp, marker));
    } else if (const auto* det = std::get_if<world::Detection>(&*m)) {
      collector.on_pixel(det->camera_id, det->stamp, det->pixel);  // analytic cameras: the pixel only
      if (record) record->write_detection(pixel_detection(det->camera_id, det->stamp, {{det->pixel, 0.0, 1.0}}));
    } else {
      continue;
    }
    for (const auto& cam : collector.cameras())
      if (cam.collector.full() && finished.insert(cam.camera).second) {
        drive.finish_camera(cam.camera);
        simulator.set_camera_on(cam.camera, false);  // nothing more to collect: stop rendering it
      }
    if (drive.done()) break;
    if (opt.progress && simulator.time() >= next_progress) {
      print_progress(simulator.time(), collector);
      next_progress = simulator.time() + 10.0;
    }
  }
  if (opt.progress && ::isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
  for (const auto& s : drive.skipped()) out.notes.push_back("camera '" + s.camera_id + "' skipped: " + s.reason);
  if (!drive.done())
    out.notes.push_back("the drive ran out of time after " + std::to_string(static_cast<int>(opt.max_duration_s)) +
                        " simulated seconds");
  out.sim_seconds = simulator.time();
  return finish(collector, std::move(out), start);
}

Collection collect_from_log(sim::MeasurementSource& source, const std::vector<sim::PixelDetection>& detections,
                            const std::map<std::string, std::pair<int, int>>& image_sizes,
                            const SelfCalibrationOptions& opt, std::unique_ptr<localization::Mcl> localizer) {
  const auto start = Clock::now();
  std::vector<std::string> ids;
  for (const auto& [id, size] : image_sizes) ids.push_back(id);
  CalibrationCollector collector(ids, opt.collector, std::move(localizer));
  std::vector<sim::PixelDetection> seen;
  for (const auto& d : detections)
    if (d.detected) seen.push_back(d);
  std::stable_sort(seen.begin(), seen.end(), [](const auto& a, const auto& b) { return a.stamp < b.stamp; });
  std::size_t next = 0;
  double first = 0.0, last = 0.0;
  bool any = false;
  while (auto m = source.next()) {
    const double t = world::stamp_of(*m);
    if (!any) first = t, any = true;
    last = t;
    // A pixel is handled before the first measurement after it, so the
    // localizer's estimate and the reference poses are those of its stamp.
    for (; next < seen.size() && seen[next].stamp < t; ++next)
      collector.on_pixel(seen[next].camera_id, seen[next].stamp, {seen[next].u, seen[next].v});
    collector.on_measurement(*m);
  }
  for (; next < seen.size(); ++next)
    collector.on_pixel(seen[next].camera_id, seen[next].stamp, {seen[next].u, seen[next].v});
  Collection out;
  out.image_sizes = image_sizes;
  out.marker_height = opt.collector.marker_height;
  out.sim_seconds = last - first;
  return finish(collector, std::move(out), start);
}

}  // namespace scenarios
