#pragma once
// Finds the robot's two-coloured marker in a camera frame, from the pixels
// alone (never the true pose), as in the paper: colour filtering, a
// classifier trained on the marker's colours (OpenCV decision trees), then
// connected components and a check of the marker's shape and colour
// transition.
//
// The trees are evaluated once per colour when training, into a lookup
// table over RGB quantized to 6 bits per channel, so classifying a frame is
// one table look-up per pixel. Training data come from rendered frames with
// their true marker masks (SceneRenderer::render_marker_mask), so nothing is
// labelled by hand.

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "world/measurements.h"

namespace cameras {

// What the detector found: the stream's marker pixel (world/measurements.h):
// centre the centroid of the marker's pixels, size_px the equivalent
// diameter 2 sqrt(area / pi), confidence how well shape, balance and colour
// transition match a marker.
using MarkerDetection = world::MarkerPixel;

struct MarkerDetectorParams {
  // Colour filter before the classifier (HSV, each in [0, 1]): pixels this
  // grey or dark are never marker.
  double min_saturation = 0.35;
  double min_value = 0.15;
  // Decision trees (cv::ml::DTrees; no cross-validation pruning, for small sets).
  int tree_max_depth = 10;
  int tree_min_sample_count = 5;
  int max_samples_per_class = 20000;  // per class, drawn at random from the frames
  // Candidate checks.
  int min_area_px = 20;             // marker pixels in a candidate (an 8 px disc has ~50)
  double min_half_fraction = 0.2;   // the smaller colour's share of the candidate's pixels
  double max_aspect_ratio = 6.0;    // of the candidate's second moments (a disc seen at a slant is an ellipse)
  double min_fill_ratio = 9.0;      // area / sqrt(det covariance): 4 pi for an ellipse, 12 for a rectangle
  double max_fill_ratio = 14.5;
  double min_solidity = 0.85;       // pixels / convex hull area: the marker is convex
  double min_confidence = 0.5;
};

// A rendered frame and its true marker labels: CV_8U, 0 background, 1 the
// marker's front colour, 2 its back colour (SceneRenderer::render_marker_mask).
struct LabelledFrame {
  cv::Mat image;  // BGR
  cv::Mat labels;
};

class MarkerDetector {
 public:
  // Deterministic: the same frames, parameters and seed give the same table.
  static MarkerDetector train(const std::vector<LabelledFrame>& frames, const MarkerDetectorParams& params = {},
                              std::uint64_t seed = 1);
  // A detector saved with save(); throws world::InputError for a missing or malformed file.
  static MarkerDetector load(const std::string& path);
  void save(const std::string& path) const;

  // The best marker candidate in a BGR frame, or nothing.
  std::optional<MarkerDetection> detect(const cv::Mat& bgr) const;
  // Per-pixel classes (CV_8U: 0 background, 1 front colour, 2 back colour).
  cv::Mat classify(const cv::Mat& bgr) const;

  const MarkerDetectorParams& params() const { return params_; }

 private:
  MarkerDetector(const MarkerDetectorParams& params, std::vector<std::uint8_t> table);
  MarkerDetectorParams params_;
  std::vector<std::uint8_t> table_;  // 64^3 classes indexed by (b >> 2) << 12 | (g >> 2) << 6 | (r >> 2)
};

}  // namespace cameras
