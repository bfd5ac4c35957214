#pragma once
// The office and a set of cameras shared by the camera tests: wall and
// ceiling mounts, wide and narrow lenses, with and without distortion, at
// two resolutions, so markers appear from ~8 px to ~60 px across.

#include <cmath>
#include <vector>

#include "cameras/camera_model.h"
#include "world/generators.h"

namespace rig {

inline double deg(double d) { return d * M_PI / 180.0; }

inline const world::WorldGeometry& office() {
  static const world::WorldGeometry w = world::make_office();
  return w;
}

inline cameras::CameraIntrinsics distorted(cameras::CameraIntrinsics k, double k1, double k2) {
  k.k1 = k1;
  k.k2 = k2;
  return k;
}

// The office's corridor runs along x for y in [4.2, 6.2]; rooms lie above and below.
inline std::vector<cameras::PinholeCamera> office_cameras() {
  using cameras::CameraIntrinsics;
  using cameras::CameraPose;
  const CameraIntrinsics vga = CameraIntrinsics::from_hfov(640, 480, deg(70));
  return {
      {vga, CameraPose::look_at({0.3, 5.2, 2.3}, {6.0, 5.2, 0.0})},                                   // corridor, west end
      {distorted(vga, -0.18, 0.03), CameraPose::look_at({19.7, 5.6, 2.3}, {13.0, 5.0, 0.0})},        // corridor, east end
      {distorted(CameraIntrinsics::from_hfov(640, 480, deg(90)), -0.25, 0.06),
       CameraPose::look_at({3.0, 11.8, 2.4}, {3.5, 8.5, 0.0})},                                       // a room above
      {CameraIntrinsics::from_hfov(640, 480, deg(90)), CameraPose::look_at({15.0, 0.2, 2.4}, {15.0, 2.6, 0.0})},  // a room below
      {CameraIntrinsics::from_hfov(640, 480, deg(80)), CameraPose::look_at({10.0, 9.0, 2.45}, {10.0, 9.0, 0.0})}, // ceiling
      {CameraIntrinsics::from_hfov(320, 240, deg(60)), CameraPose::look_at({10.0, 4.4, 1.8}, {2.0, 5.5, 0.3})},   // far, low resolution
  };
}

}  // namespace rig
