#pragma once
// The CARMEN log player: a text robot log (one message per line, CARMEN's
// logger format) replayed as a time-ordered stream of world:: measurements.
// Records read: FLASER, RLASER, ROBOTLASER1, ODOM, TRUEPOS, PARAM (laser
// offsets), '#' comments, and the camera lines CAMDET / CAMNODET
// (camera_detections.h); other records (SYNC, NEFF, ...) are counted and
// skipped. Layouts, the corrected-log rule and the stamp rule are in
// sim/logs/README.md.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/logs/camera_detections.h"
#include "sim/odometry_faults.h"
#include "sim/source.h"
#include "world/yaml_reader.h"

namespace sim {

namespace logs_detail {
struct CarmenRecord;
}

// Where beam i of an n-beam FLASER/RLASER points (the log stores no angles).
// The angular step is 1° for 180/181 beams, 0.5° for 360/361, 0.25° for
// 400/401 (CARMEN's carmen_laser_get_fov), 180°/(n-1) otherwise.
enum class CarmenBeamAngles {
  kFromMinus90,  // beam i at -90° + i·step: 180 beams cover -90°..+89° ("last beam ignored")
  kCentered,     // symmetric about straight ahead: 180 beams cover -89.5°..+89.5°
};

// A GMapping-corrected log (e.g. intel-corrected.log): FLASER x y theta are
// reference poses and the ODOM lines encode the raw odometry (README).
enum class CorrectedLogLayout { kAuto, kYes, kNo };

// What to do with a line that cannot be read (wrong field count, a bad number).
enum class CorruptLinePolicy {
  kSkip,   // count it, note "file:line: what" in problems(), go on
  kFatal,  // throw world::InputError with file and line
};

struct CarmenLogOptions {
  CarmenBeamAngles beam_angles = CarmenBeamAngles::kFromMinus90;
  // Metres. FLASER/RLASER readings at or above it are "no return" (the SICK
  // LMS writes 81.83 m for none); ROBOTLASER1 carries its own maximum range.
  double range_max = 80.0;
  // Metres. Readings below are invalid and stored as range_max ("no return"),
  // as ROS amcl does; CARMEN writes 0 for some failed readings.
  double range_min = 0.01;
  // kAuto: corrected when every one of the first (up to 20) scans has an
  // ODOM reset right after it that equals its pose, and x y theta equal
  // odom_x odom_y odom_theta.
  CorrectedLogLayout corrected_log = CorrectedLogLayout::kAuto;
  CorruptLinePolicy corrupt_lines = CorruptLinePolicy::kSkip;
  // Faults injected into the odometry readings after the stamp rule
  // (sim/odometry_faults.h), drawn from odometry_faults_seed over the
  // stream's span (dsmcl replay sets it from --seed; not a YAML key).
  OdometryFaultsConfig odometry_faults;
  std::uint64_t odometry_faults_seed = 1;
};

// Strict YAML: keys beam_angles (from_minus_90 | centered), range_max (m),
// range_min (m), corrected_log (auto | yes | no), corrupt_lines (skip | fatal),
// odometry_faults (parse_odometry_faults).
CarmenLogOptions load_carmen_log_options(const world::YamlNode& node);

struct CarmenLogStats {
  std::size_t lines = 0;
  std::size_t comments = 0;
  std::size_t params = 0;
  std::size_t odometry_lines = 0;     // ODOM
  std::size_t odometry_resets = 0;    // corrected layout: ODOM resets (no motion, not emitted)
  std::size_t front_scans = 0;        // FLASER
  std::size_t rear_scans = 0;         // RLASER
  std::size_t robot_laser_scans = 0;  // ROBOTLASER1
  std::size_t true_poses = 0;         // TRUEPOS
  std::size_t camera_lines = 0;       // CAMDET + CAMNODET
  std::size_t other_records = 0;      // known to CARMEN but unused here (SYNC, NEFF, ...)
  std::size_t corrupt_lines = 0;      // skipped under CorruptLinePolicy::kSkip
  std::size_t stamps_adjusted = 0;       // measurements whose stamp the stamp rule changed
  std::size_t scan_stamps_adjusted = 0;  // of which laser scans
  std::size_t odometry_faulty = 0;       // readings odometry_faults changed
  std::size_t odometry_dropped = 0;      // readings odometry_faults' gaps removed
  bool corrected_layout = false;
};

class CarmenLogPlayer : public MeasurementSource {
 public:
  // Reads and checks the whole file now (a 2 MB log takes milliseconds).
  // Throws world::InputError for a missing file, an empty log, or (under
  // kFatal) the first corrupt line.
  explicit CarmenLogPlayer(const std::string& path, const CarmenLogOptions& options = {});

  std::optional<world::Measurement> next() override;
  std::string description() const override;

  const CarmenLogStats& stats() const { return stats_; }
  // "file:line: what was wrong" for each skipped line, in file order.
  const std::vector<std::string>& problems() const { return problems_; }
  // Every measurement in stream order (what next() returns one by one). The
  // camera lines are in it as MarkerObservations, stamps adjusted by the
  // same rule as the measurements, each after every other measurement of
  // its stamp (as the simulator's come after its odometry and scan).
  const std::vector<world::Measurement>& measurements() const { return stream_; }
  void rewind() { cursor_ = 0; }

 private:
  // Records (in file order, stamps ruled) to stream_, the camera lines to `camera_lines`.
  void emit(std::vector<logs_detail::CarmenRecord>& records, const std::vector<bool>& is_reset,
            const std::vector<double>& stamps, bool corrected, std::vector<PixelDetection>& camera_lines);
  // The camera lines into stream_, each before the first measurement stamped after it.
  void merge_camera_lines(std::vector<PixelDetection> camera_lines);

  std::string path_;
  CarmenLogStats stats_;
  std::vector<std::string> problems_;
  std::vector<world::Measurement> stream_;
  std::size_t cursor_ = 0;
};

// The stamp rule (README "Time"): stream order is file order; scan stamps
// are raised to the previous scan's where they go back; every other stamp is
// raised to the previous stamp and lowered to the next scan's, so scans keep
// their own stamps wherever the file allows. `is_scan` marks the anchors.
// Returns how many stamps changed (and of those, how many scans' in *scans_changed).
std::size_t make_stamps_non_decreasing(std::vector<double>& stamps, const std::vector<bool>& is_scan,
                                       std::size_t* scans_changed);

}  // namespace sim
