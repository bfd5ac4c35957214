#include "cameras/online_calibration.h"

#include <cmath>
#include <cstdio>

#include "world/input_error.h"

namespace cameras {

OnlineCalibration::OnlineCalibration(const std::vector<CameraConfig>& cameras, const std::set<std::string>& calibrated,
                                     const world::WorldGeometry& world, double marker_height, const std::string& source,
                                     const OnlineCalibrationParams& params)
    : world_(world), source_(source), params_(params), marker_height_(marker_height) {
  calibrated_.source = source;
  calibrated_.pose_source = pose_source_name(PoseSource::kEstimate);  // a localizer's own estimate, online
  calibrated_.marker_height = marker_height_;
  for (const auto& c : cameras) {
    if (!c.calibration_online || calibrated.count(c.id) != 0) continue;  // --calibration FILE wins
    Camera cam{CameraObservations{c.id, PairCollector(params.pairs), {}, 0, 0, std::nullopt},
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
                                                                       const std::optional<Eigen::Vector2d>& position) {
  const auto it = cameras_.find(camera);
  if (it == cameras_.end() || it->second.done) return std::nullopt;
  Camera& cam = it->second;
  CameraObservations& obs = cam.observations;
  ++obs.seen;
  if (!position) {
    ++obs.unconfident;
    return std::nullopt;
  }
  obs.add({stamp, pixel, *position, std::nullopt}, marker_height_);
  if (!obs.collector.full()) return std::nullopt;
  cam.done = true;

  Collection one;
  one.cameras.push_back(obs);
  one.image_sizes[camera] = cam.image_size;
  one.marker_height = marker_height_;
  one.pose_source = PoseSource::kEstimate;
  Outcome out;
  try {
    const CalibrationFile file = calibrate_collection(one, {{camera, cam.truth}}, &world_, {}, source_);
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

}  // namespace cameras
