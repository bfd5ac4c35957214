#pragma once
// trajectory_<localizer>.tum (files.h trajectory_file): the estimate at each
// laser scan in the TUM format, "t x y z qx qy qz qw", z = 0 and the
// rotation about z (t, x, y with 6 decimals, the quaternion with 9).

#include <string>

#include "world/pose2.h"

namespace run_folder {

std::string tum_line(double t, const world::Pose2& pose);

}  // namespace run_folder
