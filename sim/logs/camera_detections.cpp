#include "sim/logs/camera_detections.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "text_fields.h"
#include "world/input_error.h"
#include "world/input_file.h"

namespace sim {

std::optional<PixelDetection> parse_pixel_detection(const std::string& line, const std::string& file,
                                                    int line_number) {
  const std::vector<std::string> f = logs_detail::split_fields(line);
  if (f.empty() || (f[0] != "CAMDET" && f[0] != "CAMNODET")) return std::nullopt;
  const logs_detail::FieldReader r(f, file, line_number);
  PixelDetection d;
  d.camera_id = r.text(1, "camera id");
  if (f[0] == "CAMNODET") {
    // Optional host and logger timestamp after the stamp, as CARMEN writes them.
    r.expect_count_between(3, 5, "CAMNODET <camera_id> <timestamp> [host logger_timestamp]");
    d.detected = false;
    d.stamp = r.finite(2, "timestamp");
    return d;
  }
  r.expect_count_between(7, 9, "CAMDET <camera_id> <u> <v> <size_px> <confidence> <timestamp> [host logger_timestamp]");
  d.u = r.finite(2, "u (pixels)");
  d.v = r.finite(3, "v (pixels)");
  d.size_px = r.finite(4, "size_px (pixels)");
  if (d.size_px <= 0.0) r.fail(4, "size_px > 0");
  d.confidence = r.finite(5, "confidence");
  if (d.confidence < 0.0 || d.confidence > 1.0) r.fail(5, "confidence in [0, 1]");
  d.stamp = r.finite(6, "timestamp");
  return d;
}

std::string format_pixel_detection(const PixelDetection& d) {
  std::ostringstream s;
  s.precision(17);
  if (!d.detected) {
    s << "CAMNODET " << d.camera_id << " " << d.stamp;
  } else {
    s << "CAMDET " << d.camera_id << " " << d.u << " " << d.v << " " << d.size_px << " " << d.confidence << " "
      << d.stamp;
  }
  return s.str();
}

world::MarkerObservation to_observation(const PixelDetection& d) {
  world::MarkerObservation o{d.stamp, d.camera_id, std::nullopt};
  if (d.detected) o.marker = world::MarkerPixel{{d.u, d.v}, d.size_px, d.confidence};
  return o;
}

PixelDetection to_pixel_detection(const world::MarkerObservation& o) {
  PixelDetection p;
  p.stamp = o.stamp;
  p.camera_id = o.camera_id;
  p.detected = o.marker.has_value();
  if (o.marker) {
    p.u = o.marker->centre.x();
    p.v = o.marker->centre.y();
    p.size_px = std::max(o.marker->size_px, 1.0);
    p.confidence = o.marker->confidence;
  }
  return p;
}

std::vector<PixelDetection> read_pixel_detections(const std::string& path) {
  world::check_input_file(path, "a file of CAMDET / CAMNODET lines");
  std::ifstream in(path);
  if (!in) throw world::InputError(path, 0, "", "cannot open the file");
  std::vector<PixelDetection> out;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (auto d = parse_pixel_detection(line, path, number)) out.push_back(std::move(*d));
  }
  return out;
}

}  // namespace sim
