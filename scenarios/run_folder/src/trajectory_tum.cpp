#include "run_folder/trajectory_tum.h"

#include <cmath>

#include "world/decimal_text.h"

namespace run_folder {

std::string tum_line(double t, const world::Pose2& p) {
  std::string line;
  world::append_fixed(line, t, 6);
  line += ' ';
  world::append_fixed(line, p.x, 6);
  line += ' ';
  world::append_fixed(line, p.y, 6);
  line += " 0 0 0 ";
  world::append_fixed(line, std::sin(0.5 * p.theta), 9);
  line += ' ';
  world::append_fixed(line, std::cos(0.5 * p.theta), 9);
  line += '\n';
  return line;
}

}  // namespace run_folder
