#include "online_calibration.h"

#include <cmath>

#include "scenarios/self_calibration.h"
#include "sim/camera_sensors.h"
#include "world/input_error.h"

namespace scenarios {

OnlineCalibration::OnlineCalibration(const Scenario& sc, const OnlineCalibrationParams& params)
    : scenario_(sc), params_(params), marker_height_(sc.sim.robot.description.marker_height()) {
  calibrated_.source = sc.file;
  calibrated_.pose_source = "estimate";  // a localizer's own estimate, online
  calibrated_.marker_height = marker_height_;
  for (const auto& c : sc.cameras) {
    if (!c.calibration_online || sc.calibrations.count(c.id) != 0) continue;  // --calibration FILE wins
    Camera cam{CameraObservations{c.id, cameras::PairCollector(params.pairs), {}, 0, 0, std::nullopt},
               {c.intrinsics.width, c.intrinsics.height}, c.camera(), false};
    cameras_.emplace(c.id, std::move(cam));
  }
}

bool OnlineCalibration::collecting(const std::string& camera) const {
  const auto it = cameras_.find(camera);
  return it != cameras_.end() && !it->second.done;
}

std::optional<OnlineCalibration::Outcome> OnlineCalibration::on_marker(const std::string& camera, double stamp,
                                                                       const Eigen::Vector2d& pixel,
                                                                       const localization::Estimate& estimate) {
  const auto it = cameras_.find(camera);
  if (it == cameras_.end() || it->second.done) return std::nullopt;
  Camera& cam = it->second;
  CameraObservations& obs = cam.observations;
  ++obs.seen;
  if (estimate.clusters.empty() || !confident(estimate, params_.max_position_sd_m)) {
    ++obs.unconfident;
    return std::nullopt;
  }
  const Eigen::Vector2d at = estimate.pose.translation();
  obs.detections.push_back({stamp, pixel, at, std::nullopt});
  obs.collector.offer({{at.x(), at.y(), marker_height_}, pixel});
  if (!obs.collector.full()) return std::nullopt;
  obs.full_at = stamp;
  cam.done = true;

  Collection one;
  one.cameras.push_back(obs);
  one.image_sizes[camera] = cam.image_size;
  one.marker_height = marker_height_;
  SelfCalibrationOptions options;
  options.collector.pose_source = PoseSource::kEstimate;
  options.collector.pairs = params_.pairs;
  options.collector.max_position_sd_m = params_.max_position_sd_m;
  options.collector.marker_height = marker_height_;
  Outcome out;
  try {
    const cameras::CalibrationFile file =
        calibrate_collection(one, {{camera, cam.truth}}, &scenario_.geometry, options, scenario_.file);
    out.calibration = file.cameras.front();
    calibrated_.cameras.push_back(*out.calibration);
    char text[160];
    std::snprintf(text, sizeof text, "%zu pairs, reprojection %.2f px, floor %.3f m against the true camera",
                  out.calibration->pairs, out.calibration->reprojection_rms_px,
                  out.calibration->floor_rms_m.value_or(NAN));
    out.message = text;
  } catch (const world::InputError& e) {
    // Degenerate pairs (on a line, say): the camera stays unknown; the run goes on.
    out.message = std::string("calibration failed: ") + e.what();
  }
  return out;
}

}  // namespace scenarios
