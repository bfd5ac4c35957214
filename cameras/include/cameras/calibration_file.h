#pragma once
// The calibration file `dsmcl calibrate` writes and scenarios and replays
// load: one YAML mapping with a top-level `cameras:` list, one entry per
// camera (format in cameras/README.md "Calibration file"). Camera parameters
// and the detection model are written with 17 significant digits, so a file
// loads back to the very same camera.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "cameras/calibration.h"
#include "cameras/camera_model.h"
#include "cameras/detection_model.h"
#include "world/robot_description.h"

namespace cameras {

// One method's result on a camera's pairs, for the side-by-side report.
struct MethodReport {
  std::string method;                  // "tsai", "opencv", "homography"
  double reprojection_rms_px = 0.0;    // over the pairs
  std::optional<double> floor_rms_m;   // against the true camera, where there is one
  double fx = 0.0, k1 = 0.0;           // what it found (pixels; on normalized coordinates)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // camera centre found, metres
  std::string error;                   // non-empty: the method failed on these pairs (why)
  // Written when known, read back when present (older files lack them):
  std::optional<double> cx, cy, k2;              // principal point (pixels), k2
  std::optional<double> heldout_rms_px;          // cross-validated, the figure methods are compared on
};

// A method's figures for the comparison (floor_rms_m left to the caller).
MethodReport method_report(const CalibrationResult& result);

struct CameraCalibration {
  std::string name;                    // the camera's id in the scenario
  std::string method;                  // the method whose camera this is
  std::size_t pairs = 0;                // used
  std::size_t outliers = 0;             // collected but inconsistent with the others (dropped)
  double reprojection_rms_px = 0.0;
  std::optional<double> floor_rms_m;   // null when there is no true camera (a real one)
  PinholeCamera camera{CameraIntrinsics{}, CameraPose{}};
  DetectionModel detection_model;
  // Report only (written, read back when present):
  std::optional<double> heldout_gaussian, heldout_projected;  // mean log-likelihood per held-out detection
  std::size_t detection_samples = 0;
  std::vector<MethodReport> comparison;
  // The joint refinement's report (written when known, read back when
  // present; older files lack them): the lens model estimated, how it was
  // chosen, the parameters' standard deviations, the held-out RMS.
  std::optional<LensModel> lens_model;
  std::optional<ModelSelection> model_selection;
  std::optional<CalibrationSigmas> standard_deviations;
  std::optional<double> heldout_rms_px;
};

// The result's lens model, selection, standard deviations and held-out RMS
// into its entry (the camera and figures are the caller's).
void record_refinement(CameraCalibration& entry, const CalibrationResult& result);

struct CalibrationFile {
  std::string source;            // what was calibrated from: a scenario or log path
  std::string pose_source;       // "truth" or "estimate"
  double marker_height = world::default_marker_height();  // metres: the plane the pairs lie on (key absent: the default robot's)
  std::vector<CameraCalibration> cameras;

  const CameraCalibration* find(const std::string& name) const;
};

std::string format_calibration_file(const CalibrationFile& file);
// Atomic (world::write_file_atomically); throws std::runtime_error when it cannot write.
void write_calibration_file(const std::string& path, const CalibrationFile& file);
// Strict: unknown keys, missing keys, bad values throw world::InputError with
// file, line and key.
CalibrationFile load_calibration_file(const std::string& path);

}  // namespace cameras
