#pragma once
// Camera detections carried in a log as text lines (format in
// sim/logs/README.md): what a fixed camera's marker detector saw, in pixels,
// before any calibration turns it into a floor position (world::Detection).
//
//   CAMDET <camera_id> <u> <v> <size_px> <confidence> <timestamp> [host logger_timestamp]
//   CAMNODET <camera_id> <timestamp> [host logger_timestamp]
//
// CAMNODET says the camera processed a frame and did not see the robot: the
// evidence a negative-detection update needs (an absent line says nothing).

#include <optional>
#include <string>
#include <vector>

#include "world/measurements.h"

namespace sim {

struct PixelDetection {
  double stamp = 0.0;      // seconds, the log's clock
  std::string camera_id;   // as written in the log (no spaces)
  bool detected = true;    // false for CAMNODET: a frame with no robot in it
  double u = 0.0;          // pixels, marker centre, right from the image's left edge
  double v = 0.0;          // pixels, marker centre, down from the image's top edge
  double size_px = 0.0;    // pixels, apparent marker diameter (> 0 when detected)
  double confidence = 0.0; // detector score in [0, 1]
};

// Parses one CAMDET / CAMNODET line. Nothing for lines of other records;
// world::InputError (file, line, record name, what was expected) for a
// malformed one. line_number is 1-based, for the message.
std::optional<PixelDetection> parse_pixel_detection(const std::string& line, const std::string& file,
                                                    int line_number);

// The line that parse_pixel_detection reads back to the same values
// (17 significant digits, so a round trip is exact).
std::string format_pixel_detection(const PixelDetection& detection);

// The line as the stream's camera observation (a marker, or none for
// CAMNODET), and back: a marker without a size is written as 1 px (CAMDET
// requires size_px > 0).
world::MarkerObservation to_observation(const PixelDetection& detection);
PixelDetection to_pixel_detection(const world::MarkerObservation& observation);

// Every detection line of a text file (other lines ignored), in file order.
// Throws world::InputError for a missing file or a malformed detection line.
std::vector<PixelDetection> read_pixel_detections(const std::string& path);

}  // namespace sim
