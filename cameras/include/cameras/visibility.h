#pragma once
// What a fixed camera can see past the static world: line of sight through
// walls and furniture (extruded footprints), and the floor region in view,
// used for negative detections ("the camera should have seen the robot").

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "world/geometry.h"

namespace cameras {

class PinholeCamera;

// Line-of-sight tests against the world's footprints extruded from z = 0 to
// their heights. Built once per world; the test is a loop over edges.
class LineOfSight {
 public:
  explicit LineOfSight(const world::WorldGeometry& world);

  // True when the straight segment from `from` to `to` (world frame, metres)
  // passes through no obstacle. An obstacle whose footprint contains `from`
  // is ignored (a camera mounted on a wall looks out of it); a `to` inside a
  // footprint and below its top is hidden.
  bool clear(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;

 private:
  struct Prism {
    std::vector<Eigen::Vector2d> outline;
    Eigen::Vector2d lo, hi;  // bounding box, metres
    double height;
  };
  std::vector<Prism> prisms_;
};

// A region of the floor: outer boundaries and holes (obstacles' shadows),
// world frame, metres, accurate to the resolution it was computed at.
struct FloorRegion {
  std::vector<std::vector<Eigen::Vector2d>> outer;
  std::vector<std::vector<Eigen::Vector2d>> holes;

  bool contains(const Eigen::Vector2d& point) const;
  double area() const;  // m^2
  bool empty() const { return outer.empty(); }
};

struct VisibleFloorParams {
  double plane_height = 0.0;  // metres: 0 for the floor, the marker's height for the marker's region
  double resolution = 0.05;   // metres: the grid the region is traced on
  double max_range = std::numeric_limits<double>::infinity();  // metres from the camera, along the floor
};

// The part of the plane z = plane_height inside the world's bounds that is in
// the image (lens distortion included) and not hidden behind obstacles.
// Traced on a grid: boundaries are within one resolution step of the truth.
FloorRegion visible_floor_region(const PinholeCamera& camera, const world::WorldGeometry& world,
                                 const VisibleFloorParams& params = {});

}  // namespace cameras
