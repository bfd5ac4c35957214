#include "pairs_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "world/input_error.h"

namespace tools {
namespace {

const char* const kColumns[] = {"camera", "x", "y", "z", "u", "v"};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

}  // namespace

PairsCsv read_pairs_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw world::InputError(path, 0, "", "cannot open the pairs file");
  PairsCsv out;
  std::string line;
  int number = 0;
  int plane_line = 0;  // the first row's: its z is the plane
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // written on Windows
    const std::vector<std::string> cells = split(line);
    if (number == 1) {
      bool header = cells.size() == 6;
      for (std::size_t i = 0; header && i < 6; ++i) header = trimmed(cells[i]) == kColumns[i];
      if (!header) throw world::InputError(path, 1, "", "expected the header camera,x,y,z,u,v");
      continue;
    }
    if (trimmed(line).empty()) continue;
    if (cells.size() != 6)
      throw world::InputError(path, number, "", "expected 6 columns (camera,x,y,z,u,v), found " +
                                                    std::to_string(cells.size()));
    const std::string camera = trimmed(cells[0]);
    if (camera.empty()) throw world::InputError(path, number, "camera", "expected a camera id (column 1)");
    double v[5];
    for (int i = 0; i < 5; ++i) {
      const std::string cell = trimmed(cells[i + 1]);
      char* end = nullptr;
      errno = 0;
      v[i] = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v[i]))
        throw world::InputError(path, number, kColumns[i + 1],
                                "expected a finite number (column " + std::to_string(i + 2) + "), found '" + cell + "'");
    }
    if (plane_line == 0) out.plane_height = v[2], plane_line = number;
    // The same tolerance as the calibration's coplanarity check (1 mm).
    if (std::abs(v[2] - out.plane_height) > cameras::CalibrationOptions{}.max_height_spread_m) {
      std::ostringstream m;
      m << "expected z = " << out.plane_height << " as on line " << plane_line
        << " (column 4): a calibration file holds one marker plane, found " << v[2];
      throw world::InputError(path, number, "z", m.str());
    }
    out.cameras[camera].push_back({{v[0], v[1], v[2]}, {v[3], v[4]}});
  }
  if (number == 0) throw world::InputError(path, 0, "", "empty: expected the header camera,x,y,z,u,v and rows");
  if (out.cameras.empty()) throw world::InputError(path, number, "", "no pairs under the header");
  return out;
}

}  // namespace tools
