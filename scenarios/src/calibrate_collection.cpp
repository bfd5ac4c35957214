// calibrate_collection (self_calibration.h): the three methods side by side
// on each camera's pairs, and the detection model through the chosen camera.

#include <algorithm>
#include <stdexcept>

#include "cameras/detection_model.h"
#include "cameras/visibility.h"
#include "scenarios/self_calibration.h"
#include "world/input_error.h"

namespace scenarios {
namespace {

const cameras::CalibrationMethod kMethods[] = {cameras::CalibrationMethod::kTsai, cameras::CalibrationMethod::kOpenCv,
                                               cameras::CalibrationMethod::kHomography};

struct MethodOutcome {
  std::optional<cameras::CalibrationResult> result;
  cameras::MethodReport report;
  std::size_t dropped = 0;  // pairs left out as gross errors
};

MethodOutcome run_method(cameras::CalibrationMethod method, const std::vector<cameras::CalibrationPair>& pairs,
                         std::pair<int, int> size, const cameras::PinholeCamera* truth,
                         const cameras::FloorRegion& region, double plane, const SelfCalibrationOptions& opt) {
  MethodOutcome out;
  out.report.method = cameras::method_name(method);
  try {
    out.result = cameras::calibrate_robust(method, pairs, size.first, size.second, opt.calibration,
                                           opt.outlier_threshold_px, &out.dropped);
  } catch (const cameras::CalibrationError& e) {
    out.report.error = e.what();
    return out;
  }
  const cameras::PinholeCamera& cam = out.result->camera;
  out.report.reprojection_rms_px = out.result->reprojection_rms_px;
  out.report.fx = cam.intrinsics().fx;
  out.report.k1 = cam.intrinsics().k1;
  out.report.position = cam.pose().position;
  if (truth) out.report.floor_rms_m = cameras::floor_rms_m(cam, *truth, region, plane);
  return out;
}

// Every detection through the calibrated camera, but those the calibration
// would have dropped as gross errors (more than max_error_px from where the
// camera puts the robot's position).
std::vector<cameras::DetectionSample> detection_samples(const CameraObservations& obs,
                                                        const cameras::PinholeCamera& camera, double plane,
                                                        double max_error_px) {
  std::vector<cameras::DetectionSample> out;
  for (const auto& d : obs.detections) {
    const auto px = camera.project({d.reference.x(), d.reference.y(), plane});
    if (!px || (*px - d.pixel).norm() > max_error_px) continue;
    if (auto s = cameras::make_detection_sample(camera, d.pixel, plane, d.reference)) out.push_back(*s);
  }
  return out;
}

}  // namespace

cameras::CalibrationFile calibrate_collection(const Collection& collection,
                                              const std::map<std::string, cameras::PinholeCamera>& true_cameras,
                                              const world::WorldGeometry* world, const SelfCalibrationOptions& opt,
                                              const std::string& source) {
  cameras::CalibrationFile file;
  file.source = source;
  file.pose_source = pose_source_name(opt.collector.pose_source);
  const double plane = collection.marker_height;
  file.marker_height = plane;
  for (const CameraObservations& obs : collection.cameras) {
    const std::string key = "cameras." + obs.camera;
    const auto& collected = obs.collector.pairs();
    if (collected.empty()) {
      std::string why = "never saw the robot: no calibration pairs";
      if (obs.unconfident > 0) why += " (" + std::to_string(obs.unconfident) + " sightings while the localizer was unsure)";
      throw world::InputError(source, 0, key, why);
    }
    const std::vector<cameras::CalibrationPair>& pairs = collected;
    try {
      cameras::check_pairs(pairs, opt.calibration);
    } catch (const cameras::CalibrationError& e) {
      throw world::InputError(source, 0, key, e.what());
    }
    const auto truth_it = true_cameras.find(obs.camera);
    const cameras::PinholeCamera* truth = truth_it == true_cameras.end() ? nullptr : &truth_it->second;
    cameras::FloorRegion region;
    if (truth && world) {
      cameras::VisibleFloorParams vp;
      vp.plane_height = plane;
      region = cameras::visible_floor_region(*truth, *world, vp);
    }
    const std::pair<int, int> size = collection.image_sizes.at(obs.camera);

    cameras::CameraCalibration cal;
    cal.name = obs.camera;
    std::optional<cameras::CalibrationResult> chosen;
    for (const auto method : kMethods) {
      MethodOutcome m = run_method(method, pairs, size, truth && world ? truth : nullptr, region, plane, opt);
      if (method == opt.method) {
        if (!m.result) throw world::InputError(source, 0, key, cameras::method_name(method) + ": " + m.report.error);
        chosen = m.result;
        cal.floor_rms_m = m.report.floor_rms_m;
        cal.outliers = m.dropped;
      }
      cal.comparison.push_back(m.report);
    }
    cal.method = cameras::method_name(opt.method);
    cal.pairs = chosen->pairs;
    cal.reprojection_rms_px = chosen->reprojection_rms_px;
    cal.camera = chosen->camera;

    const auto samples = detection_samples(obs, cal.camera, plane, opt.outlier_threshold_px);
    // Blocks of consecutive detections alternate between fitting and scoring;
    // at least two of each even for a short drive.
    const std::size_t block = std::max<std::size_t>(1, std::min(opt.model_block_size, samples.size() / 4));
    try {
      const cameras::DetectionModelFit fit = cameras::fit_detection_models(samples, block);
      // Both forms are written (the file's `type` says which one is used).
      cal.detection_model = fit.projected;
      cal.detection_model.mean = fit.gaussian.mean;
      cal.detection_model.covariance = fit.gaussian.covariance;
      cal.detection_model.kind = fit.best().kind;
      cal.heldout_gaussian = fit.heldout_gaussian;
      cal.heldout_projected = fit.heldout_projected;
    } catch (const std::invalid_argument& e) {
      throw world::InputError(source, 0, key, std::string("too few detections for the detection model: ") + e.what());
    }
    cal.detection_samples = samples.size();
    file.cameras.push_back(std::move(cal));
  }
  return file;
}

}  // namespace scenarios
