#pragma once
// Pairs each marker pixel a camera found with where the robot was at the
// pixel's capture stamp (DESIGN.md "Time"), for self-calibration. Where the
// robot was comes from a RobotPositions: the reference poses interpolated
// around the stamp, or the robot's own localizer's estimate at the stamp
// (scenarios::CalibrationCollector builds either from the stream). A pixel
// whose position is not known yet (the reference pose after it has not
// come) waits for retry(); one the localizer is unsure of is counted and
// dropped (the reviewer's question: how much error does the robot's own
// estimate cause?).

#include <Eigen/Core>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cameras/calibration_collection.h"
#include "cameras/pair_collector.h"
#include "world/robot_description.h"

namespace cameras {

// Where the robot was at a past stamp, for a calibration pair.
class RobotPositions {
 public:
  struct At {
    enum class Kind {
      kKnown,    // `position` (and `truth`, where the stream has one)
      kNotYet,   // the stream has not reached the stamp's far side yet: ask again later
      kUnsure,   // the localizer's estimate is not trusted there
      kUnknown,  // nothing can say (before the first reference pose, older than kept)
    };
    Kind kind = Kind::kUnknown;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    std::optional<Eigen::Vector2d> truth;
  };
  virtual ~RobotPositions() = default;
  virtual At at(double stamp) const = 0;
};

struct CalibrationCollectorParams {
  PairCollectorParams pairs;
  double marker_height = world::default_marker_height();  // metres: the plane the marker moves in
};

class CalibrationCollector {
 public:
  // `cameras`: the ids to collect for (pixels of other cameras are ignored).
  CalibrationCollector(const std::vector<std::string>& cameras, const CalibrationCollectorParams& params);

  // The marker seen at `pixel` by `camera` in a frame captured at `stamp`,
  // paired with `positions.at(stamp)`.
  void on_pixel(const std::string& camera, double stamp, const Eigen::Vector2d& pixel, const RobotPositions& positions);
  // The pixels that waited, asked again in the order they came (call after
  // `positions` took a measurement).
  void retry(const RobotPositions& positions);
  // Drops the pixels still waiting (the stream's end).
  void finish() { waiting_.clear(); }

  const CameraObservations* camera(const std::string& id) const;
  const std::vector<CameraObservations>& cameras() const { return cameras_; }
  bool all_full() const;

 private:
  struct Waiting {
    std::size_t camera;
    double stamp;
    Eigen::Vector2d pixel;
  };
  // Uses, drops or (kNotYet) returns false for the caller to keep.
  bool pair(std::size_t camera, double stamp, const Eigen::Vector2d& pixel, const RobotPositions& positions);

  CalibrationCollectorParams params_;
  std::vector<CameraObservations> cameras_;
  std::map<std::string, std::size_t> index_;
  std::vector<Waiting> waiting_;
};

}  // namespace cameras
