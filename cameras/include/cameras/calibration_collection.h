#pragma once
// What the cameras saw while the robot's position was known (the paper's
// 3.2.2), and its calibration (3.2.3): each camera's sightings paired with
// where the robot was at each sighting's stamp, kept as calibration pairs
// (PairCollector: 0.2 m apart, up to 200) and as detections for the
// detection model. calibrate_collection runs Tsai's coplanar method, OpenCV's
// calibrateCamera and a plain homography side by side on each camera's pairs
// and learns the detection model through the chosen camera. The collection
// is made by cameras::CalibrationCollector (`dsmcl calibrate`) or
// cameras::OnlineCalibration (during a run).

#include <Eigen/Core>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cameras/calibration.h"
#include "cameras/calibration_file.h"
#include "cameras/pair_collector.h"
#include "world/geometry.h"
#include "world/robot_description.h"

namespace cameras {

// Where a pair's robot position comes from: the reference pose (the
// simulator's truth, a log's reference poses) or the robot's own estimate.
enum class PoseSource { kTruth, kEstimate };
std::string pose_source_name(PoseSource source);
std::optional<PoseSource> parse_pose_source(const std::string& name);

// One marker sighting with the robot's position at its stamp.
struct ObservedDetection {
  double stamp = 0.0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  Eigen::Vector2d reference = Eigen::Vector2d::Zero();  // from the pose source, metres
  std::optional<Eigen::Vector2d> truth;                 // the reference pose, where the stream has one
};

struct CameraObservations {
  std::string camera;
  PairCollector collector;
  std::vector<ObservedDetection> detections;  // every one with a trusted position, in time order
  std::size_t seen = 0;          // pixels offered (trusted or not)
  std::size_t unconfident = 0;   // estimate: dropped while the localizer was unsure
  std::optional<double> full_at; // stamp when the collector reached its target

  // A sighting with a trusted position: kept as a detection and offered as
  // the pair (reference on the plane at `plane` metres, pixel).
  void add(const ObservedDetection& detection, double plane);
};

struct Collection {
  std::vector<CameraObservations> cameras;  // simulation: in the order asked for; log: by camera id
  std::map<std::string, std::pair<int, int>> image_sizes;  // camera -> (width, height), pixels
  std::vector<std::string> notes;  // what a user should know (a leg skipped, the drive ran out of time)
  double marker_height = world::default_marker_height();  // metres: the plane of every pair
  PoseSource pose_source = PoseSource::kTruth;             // written into the file
  double sim_seconds = 0.0;
  double wall_seconds = 0.0;
};

struct CollectionCalibrationOptions {
  CalibrationMethod method = CalibrationMethod::kTsai;  // whose camera is written
  CalibrationOptions calibration;
  std::size_t model_block_size = 20;  // detections per held-out block (fit_detection_models)
  // Pairs further than this from the camera the others give are dropped
  // (calibrate_robust): a gross error of the pose source or the detector,
  // not pixel noise (the estimate's few centimetres are ~5 px).
  double outlier_threshold_px = 20.0;
};

// Calibrates every camera of `collection`. `true_cameras` (by id; may be
// empty) and `world` give floor_rms_m. Degenerate input (a camera that never
// saw the robot, too few pairs, pairs on a line) is world::InputError at
// `source`, key `cameras.<id>`.
CalibrationFile calibrate_collection(const Collection& collection,
                                     const std::map<std::string, PinholeCamera>& true_cameras,
                                     const world::WorldGeometry* world, const CollectionCalibrationOptions& options,
                                     const std::string& source);

}  // namespace cameras
