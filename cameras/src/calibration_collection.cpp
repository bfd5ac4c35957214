// calibrate_collection (calibration_collection.h): the three methods side by
// side on each camera's pairs, and the detection model through the chosen
// camera; and the collection's small pieces.

#include <algorithm>
#include <stdexcept>

#include "cameras/calibration_collection.h"
#include "cameras/detection_model.h"
#include "cameras/visibility.h"
#include "world/input_error.h"

namespace cameras {

std::string pose_source_name(PoseSource source) { return source == PoseSource::kTruth ? "truth" : "estimate"; }

std::optional<PoseSource> parse_pose_source(const std::string& name) {
  if (name == "truth") return PoseSource::kTruth;
  if (name == "estimate") return PoseSource::kEstimate;
  return std::nullopt;
}

void CameraObservations::add(const ObservedDetection& d, double plane) {
  detections.push_back(d);
  if (collector.offer({{d.reference.x(), d.reference.y(), plane}, d.pixel}) && collector.full()) full_at = d.stamp;
}

namespace {

const CalibrationMethod kMethods[] = {CalibrationMethod::kTsai, CalibrationMethod::kOpenCv,
                                               CalibrationMethod::kHomography};

struct MethodOutcome {
  std::optional<CalibrationResult> result;
  MethodReport report;
  std::size_t dropped = 0;  // pairs left out as gross errors
};

MethodOutcome run_method(CalibrationMethod method, const std::vector<CalibrationPair>& pairs,
                         std::pair<int, int> size, const PinholeCamera* truth,
                         const FloorRegion& region, double plane, const CollectionCalibrationOptions& opt) {
  MethodOutcome out;
  out.report.method = method_name(method);
  try {
    out.result = calibrate_robust(method, pairs, size.first, size.second, opt.calibration,
                                           opt.outlier_threshold_px, &out.dropped);
  } catch (const CalibrationError& e) {
    out.report.error = e.what();
    return out;
  }
  out.report = method_report(*out.result);  // its figures, lens and held-out error
  if (truth) out.report.floor_rms_m = floor_rms_m(out.result->camera, *truth, region, plane);
  return out;
}

// Every detection through the calibrated camera, but those the calibration
// would have dropped as gross errors (more than max_error_px from where the
// camera puts the robot's position).
std::vector<DetectionSample> detection_samples(const CameraObservations& obs,
                                                        const PinholeCamera& camera, double plane,
                                                        double max_error_px) {
  std::vector<DetectionSample> out;
  for (const auto& d : obs.detections) {
    const auto px = camera.project({d.reference.x(), d.reference.y(), plane});
    if (!px || (*px - d.pixel).norm() > max_error_px) continue;
    if (auto s = make_detection_sample(camera, d.pixel, plane, d.reference)) out.push_back(*s);
  }
  return out;
}

}  // namespace

CalibrationFile calibrate_collection(const Collection& collection,
                                     const std::map<std::string, PinholeCamera>& true_cameras,
                                     const world::WorldGeometry* world, const CollectionCalibrationOptions& opt,
                                     const std::string& source) {
  CalibrationFile file;
  file.source = source;
  file.pose_source = pose_source_name(collection.pose_source);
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
    const std::vector<CalibrationPair>& pairs = collected;
    try {
      check_pairs(pairs, opt.calibration);
    } catch (const CalibrationError& e) {
      throw world::InputError(source, 0, key, e.what());
    }
    const auto truth_it = true_cameras.find(obs.camera);
    const PinholeCamera* truth = truth_it == true_cameras.end() ? nullptr : &truth_it->second;
    FloorRegion region;
    if (truth && world) {
      VisibleFloorParams vp;
      vp.plane_height = plane;
      region = visible_floor_region(*truth, *world, vp);
    }
    const std::pair<int, int> size = collection.image_sizes.at(obs.camera);

    CameraCalibration cal;
    cal.name = obs.camera;
    std::optional<CalibrationResult> chosen;
    for (const auto method : kMethods) {
      MethodOutcome m = run_method(method, pairs, size, truth && world ? truth : nullptr, region, plane, opt);
      if (method == opt.method) {
        if (!m.result) throw world::InputError(source, 0, key, method_name(method) + ": " + m.report.error);
        chosen = m.result;
        cal.floor_rms_m = m.report.floor_rms_m;
        cal.outliers = m.dropped;
      }
      cal.comparison.push_back(m.report);
    }
    cal.method = method_name(opt.method);
    cal.pairs = chosen->pairs;
    cal.reprojection_rms_px = chosen->reprojection_rms_px;
    cal.camera = chosen->camera;

    const auto samples = detection_samples(obs, cal.camera, plane, opt.outlier_threshold_px);
    // Blocks of consecutive detections alternate between fitting and scoring;
    // at least two of each even for a short drive.
    const std::size_t block = std::max<std::size_t>(1, std::min(opt.model_block_size, samples.size() / 4));
    try {
      const DetectionModelFit fit = fit_detection_models(samples, block);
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
    record_refinement(cal, *chosen);  // lens model, its choice, standard deviations
    file.cameras.push_back(std::move(cal));
  }
  return file;
}

}  // namespace cameras
