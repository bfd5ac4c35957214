#pragma once
// `dsmcl calibrate --from-pairs FILE.csv`: anyone's (world point, pixel)
// pairs, one a row under the header `camera,x,y,z,u,v` (world metres, z the
// marker plane's height; pixels, u right, v down, origin top-left as
// camera_model.h). Strict: a bad row is world::InputError with the file, its
// line and the column.

#include <map>
#include <string>
#include <vector>

#include "cameras/calibration.h"

namespace tools {

struct PairsCsv {
  std::map<std::string, std::vector<cameras::CalibrationPair>> cameras;  // by camera id, in file order
  double plane_height = 0.0;  // metres: every row's z (a calibration file holds one marker plane)
};

PairsCsv read_pairs_csv(const std::string& path);

}  // namespace tools
