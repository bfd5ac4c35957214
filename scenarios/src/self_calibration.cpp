#include "scenarios/self_calibration.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <set>
#include <cstdio>
#include <stdexcept>

#include "cameras/detection_model.h"
#include "cameras/visibility.h"
#include "scenarios/camera_wiring.h"
#include "sim/stream_loop.h"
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

std::vector<const cameras::CameraConfig*> chosen_cameras(const Scenario& sc, const std::vector<std::string>& ids) {
  std::vector<const cameras::CameraConfig*> out;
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
  mcl->initialize_gaussian(sc.sim.robots[0].robot.start, sigma.cwiseProduct(sigma).asDiagonal());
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

// The collector's side of a calibration run: reference poses, odometry and
// scans, and the markers the cameras found (a frame's, an analytic
// camera's or a log's line: the same observation).
class Collecting : public sim::StreamConsumer {
 public:
  explicit Collecting(CalibrationCollector& collector) : collector_(collector) {}
  void consume(const world::Measurement& m) override {
    const double t = world::stamp_of(m);
    if (!first_) first_ = t;
    last_ = t;
    if (const auto* o = std::get_if<world::MarkerObservation>(&m)) {
      if (o->marker && o->robot == 0) collector_.on_pixel(o->camera_id, o->stamp, o->marker->centre);
      return;
    }
    collector_.on_measurement(m);
  }
  double seconds() const { return first_ ? last_ - *first_ : 0.0; }

 private:
  CalibrationCollector& collector_;
  std::optional<double> first_;
  double last_ = 0.0;
};

// The drive's stream as a CARMEN log (its camera observations as CAMDET / CAMNODET lines).
class Recording : public sim::StreamConsumer {
 public:
  explicit Recording(sim::CarmenLogWriter& writer) : writer_(writer) {}
  void consume(const world::Measurement& m) override { writer_.write(m); }

 private:
  sim::CarmenLogWriter& writer_;
};

// The calibration drive's end: a camera with all its pairs is passed over
// (its legs dropped, its rendering stopped), and the drive is through when
// every camera is.
class DriveSupervision : public sim::StreamConsumer {
 public:
  DriveSupervision(const CalibrationCollector& collector, sim::CalibrationDrive& drive, sim::Simulator& simulator,
                   bool progress)
      : collector_(collector), drive_(drive), simulator_(simulator), progress_(progress) {}
  void consume(const world::Measurement& m) override {
    if (!std::holds_alternative<world::MarkerObservation>(m)) return;
    for (const auto& cam : collector_.cameras())
      if (cam.collector.full() && finished_.insert(cam.camera).second) {
        drive_.finish_camera(cam.camera);
        simulator_.set_camera_on(cam.camera, false);  // nothing more to collect: stop rendering it
      }
    if (progress_ && !drive_.done() && simulator_.time() >= next_progress_) {
      print_progress(simulator_.time(), collector_);
      next_progress_ = simulator_.time() + 10.0;
    }
  }
  // Also when the last legs were skipped or ended out of any camera's view.
  bool done() const override { return drive_.done(); }

 private:
  const CalibrationCollector& collector_;
  sim::CalibrationDrive& drive_;
  sim::Simulator& simulator_;
  const bool progress_;
  std::set<std::string> finished_;
  double next_progress_ = 0.0;
};

cameras::Collection finish(CalibrationCollector& collector, cameras::Collection out, Clock::time_point start) {
  collector.finish();
  out.cameras = collector.cameras();
  out.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

}  // namespace

cameras::Collection collect_from_simulation(const Scenario& sc, const std::vector<std::string>& camera_ids,
                                            const SelfCalibrationOptions& opt, sim::CarmenLogWriter* record) {
  const auto start = Clock::now();
  const std::vector<const cameras::CameraConfig*> chosen = chosen_cameras(sc, camera_ids);
  sim::SimulatorConfig config = sc.sim;
  config.duration_s = opt.max_duration_s;
  // The calibration drive is its own experiment: the scenario's events (a
  // kidnap, a camera switched off) would break the known pose or hide the robot.
  config.events.clear();
  sim::Simulator simulator(config);
  cameras::CameraPipeline pipeline(camera_setup(sc));
  attach_cameras(pipeline, simulator);

  CollectorParams params = opt.collector;
  params.marker_height = sc.sim.robots[0].robot.description.marker_height();
  const double clearance = sim::planning_clearance(sc.sim.robots[0].robot);
  const world::DistanceField field(*sc.map, std::max(2.0, 2.0 * clearance));
  std::vector<sim::CameraRoute> routes;
  std::vector<std::string> ids;
  cameras::Collection out;
  out.pose_source = params.pose_source;
  sim::CoverageParams coverage;
  coverage.clearance = clearance;
  // Enough sweep for the target: pairs are kept 0.2 m apart along the path,
  // and the turns and the region's edges (marker partly out of view) lose some.
  coverage.min_sweep_length =
      2.0 * static_cast<double>(params.pairs.target_pairs) * std::max(params.pairs.min_spacing_m, 0.05);
  for (const cameras::CameraConfig* c : chosen) {
    routes.push_back(sim::camera_route(*c, sc.geometry, params.marker_height, *sc.map, field, coverage));
    ids.push_back(c->id);
    out.image_sizes[c->id] = {c->intrinsics.width, c->intrinsics.height};
  }
  out.marker_height = params.marker_height;
  sim::ControllerConfig driving = sc.sim.robots[0].controller;
  driving.speed = opt.speed;
  auto owned = std::make_unique<sim::CalibrationDrive>(*sc.map, sc.sim.robots[0].robot, driving, routes, clearance);
  sim::CalibrationDrive& drive = *owned;
  simulator.set_controller(std::move(owned));

  CalibrationCollector collector(
      ids, params, params.pose_source == cameras::PoseSource::kEstimate ? tracking_localizer(sc) : nullptr);
  MarkerFinding stream(simulator, pipeline);
  Collecting collecting(collector);
  std::optional<Recording> recording;
  if (record) recording.emplace(*record);
  DriveSupervision supervision(collector, drive, simulator, opt.progress);
  std::vector<sim::StreamConsumer*> consumers{&collecting};
  if (recording) consumers.push_back(&*recording);
  consumers.push_back(&supervision);
  sim::run_loop(stream, consumers);
  if (opt.progress && ::isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
  for (const auto& s : drive.skipped()) out.notes.push_back("camera '" + s.camera_id + "' skipped: " + s.reason);
  if (!drive.done())
    out.notes.push_back("the drive ran out of time after " + std::to_string(static_cast<int>(opt.max_duration_s)) +
                        " simulated seconds");
  out.sim_seconds = simulator.time();
  return finish(collector, std::move(out), start);
}

cameras::Collection collect_from_log(sim::MeasurementSource& source,
                                     const std::map<std::string, std::pair<int, int>>& image_sizes,
                                     const SelfCalibrationOptions& opt, std::unique_ptr<localization::Mcl> localizer) {
  const auto start = Clock::now();
  std::vector<std::string> ids;
  for (const auto& [id, size] : image_sizes) ids.push_back(id);
  CalibrationCollector collector(ids, opt.collector, std::move(localizer));
  Collecting collecting(collector);
  sim::run_loop(source, {&collecting});
  cameras::Collection out;
  out.pose_source = opt.collector.pose_source;
  out.image_sizes = image_sizes;
  out.marker_height = opt.collector.marker_height;
  out.sim_seconds = collecting.seconds();
  return finish(collector, std::move(out), start);
}

}  // namespace scenarios
