#include "cameras/marker_detector.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/ml.hpp>
#include <random>

#include "world/input_error.h"

namespace cameras {
namespace {

constexpr int kLevels = 64;  // quantization levels per channel
constexpr int kTableSize = kLevels * kLevels * kLevels;

int table_index(int b, int g, int r) { return (b >> 2) << 12 | (g >> 2) << 6 | (r >> 2); }

struct Rgb {
  double r, g, b;  // [0, 1]
};

// The colour at the middle of a table cell.
Rgb cell_colour(int index) {
  const auto level = [](int q) { return (q * 4 + 1.5) / 255.0; };
  return {level(index & 63), level((index >> 6) & 63), level((index >> 12) & 63)};
}

// HSV saturation and value, [0, 1].
void saturation_value(const Rgb& c, double& s, double& v) {
  v = std::max({c.r, c.g, c.b});
  const double lo = std::min({c.r, c.g, c.b});
  s = v > 0.0 ? (v - lo) / v : 0.0;
}

// Features the trees see: chromaticity (brightness-free), saturation, value
// and the hue as a saturation-weighted unit vector (no wrap-around at red).
constexpr int kFeatures = 7;
void features(const Rgb& c, float* out) {
  double s = 0.0, v = 0.0;
  saturation_value(c, s, v);
  const double sum = std::max(1e-6, c.r + c.g + c.b);
  const double hue = std::atan2(std::sqrt(3.0) * (c.g - c.b), 2.0 * c.r - c.g - c.b);
  const double f[kFeatures] = {c.r / sum, c.g / sum, c.b / sum, s, v, s * std::cos(hue), s * std::sin(hue)};
  for (int i = 0; i < kFeatures; ++i) out[i] = static_cast<float>(f[i]);
}

bool passes_colour_filter(const Rgb& c, const MarkerDetectorParams& p) {
  double s = 0.0, v = 0.0;
  saturation_value(c, s, v);
  return s >= p.min_saturation && v >= p.min_value;
}

}  // namespace

MarkerDetector::MarkerDetector(const MarkerDetectorParams& params, std::vector<std::uint8_t> table)
    : params_(params), table_(std::move(table)) {
  assert(table_.size() == static_cast<std::size_t>(kTableSize));
}

MarkerDetector MarkerDetector::train(const std::vector<LabelledFrame>& frames, const MarkerDetectorParams& params,
                                     std::uint64_t seed) {
  // Pool the table cells seen under each class (with repeats: frequent colours weigh more).
  std::vector<int> cells[3];
  for (const LabelledFrame& f : frames) {
    assert(f.image.type() == CV_8UC3 && f.labels.type() == CV_8U && f.image.size() == f.labels.size());
    for (int v = 0; v < f.image.rows; ++v) {
      const auto* px = f.image.ptr<cv::Vec3b>(v);
      const auto* lab = f.labels.ptr<std::uint8_t>(v);
      for (int u = 0; u < f.image.cols; ++u) {
        const int index = table_index(px[u][0], px[u][1], px[u][2]);
        if (lab[u] <= 2 && passes_colour_filter(cell_colour(index), params)) cells[lab[u]].push_back(index);
      }
    }
  }
  std::mt19937_64 rng(seed);
  std::vector<float> samples;
  std::vector<int> responses;
  for (int label = 0; label < 3; ++label) {
    std::vector<int>& pool = cells[label];
    // A seeded partial Fisher-Yates shuffle (std::shuffle's algorithm is not
    // pinned by the standard; this is, so every platform draws the same set).
    const std::size_t keep = std::min(pool.size(), static_cast<std::size_t>(params.max_samples_per_class));
    for (std::size_t i = 0; i < keep; ++i) {
      const std::size_t j = i + static_cast<std::size_t>(rng() % (pool.size() - i));
      std::swap(pool[i], pool[j]);
      float f[kFeatures];
      features(cell_colour(pool[i]), f);
      samples.insert(samples.end(), f, f + kFeatures);
      responses.push_back(label);
    }
  }
  std::vector<std::uint8_t> table(kTableSize, 0);
  if (cells[1].empty() || cells[2].empty()) return MarkerDetector(params, table);  // nothing to learn: sees nothing

  cv::Ptr<cv::ml::DTrees> trees = cv::ml::DTrees::create();
  trees->setMaxDepth(params.tree_max_depth);
  trees->setMinSampleCount(params.tree_min_sample_count);
  trees->setCVFolds(0);  // pruning by cross-validation fails on small sets (DEPENDENCIES.md)
  trees->setUseSurrogates(false);
  trees->setMaxCategories(3);
  const cv::Mat x(static_cast<int>(responses.size()), kFeatures, CV_32F, samples.data());
  const cv::Mat y(static_cast<int>(responses.size()), 1, CV_32S, responses.data());
  trees->train(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, y));

  // Evaluate the trees once per colour cell that passes the colour filter.
  std::vector<int> candidates;
  std::vector<float> cell_features;
  for (int index = 0; index < kTableSize; ++index) {
    const Rgb c = cell_colour(index);
    if (!passes_colour_filter(c, params)) continue;
    candidates.push_back(index);
    float f[kFeatures];
    features(c, f);
    cell_features.insert(cell_features.end(), f, f + kFeatures);
  }
  cv::Mat predicted;
  trees->predict(cv::Mat(static_cast<int>(candidates.size()), kFeatures, CV_32F, cell_features.data()), predicted);
  for (std::size_t i = 0; i < candidates.size(); ++i)
    table[candidates[i]] = static_cast<std::uint8_t>(std::lround(predicted.at<float>(static_cast<int>(i))));
  return MarkerDetector(params, std::move(table));
}

cv::Mat MarkerDetector::classify(const cv::Mat& bgr) const {
  assert(bgr.type() == CV_8UC3);
  cv::Mat labels(bgr.size(), CV_8U);
  for (int v = 0; v < bgr.rows; ++v) {
    const auto* px = bgr.ptr<cv::Vec3b>(v);
    auto* out = labels.ptr<std::uint8_t>(v);
    for (int u = 0; u < bgr.cols; ++u) out[u] = table_[table_index(px[u][0], px[u][1], px[u][2])];
  }
  return labels;
}

namespace {

// Moments of one colour's pixels in a candidate.
struct Moments {
  double n = 0, su = 0, sv = 0, suu = 0, svv = 0, suv = 0;
  void add(double u, double v) {
    n += 1, su += u, sv += v, suu += u * u, svv += v * v, suv += u * v;
  }
  void add(const Moments& o) { n += o.n, su += o.su, sv += o.sv, suu += o.suu, svv += o.svv, suv += o.suv; }
  Eigen::Vector2d mean() const { return {su / n, sv / n}; }
  Eigen::Matrix2d covariance() const {
    const Eigen::Vector2d m = mean();
    Eigen::Matrix2d c;
    c << suu / n - m.x() * m.x(), suv / n - m.x() * m.y(), suv / n - m.x() * m.y(), svv / n - m.y() * m.y();
    return c + Eigen::Matrix2d::Identity() / 12.0;  // a pixel is a unit square, not a point
  }
};

// A component's marker pixels over the area of their convex hull (hull of
// pixel centres grown by half a pixel: area + perimeter / 2 + 1).
double solidity(const cv::Mat& labels, const cv::Mat& components, int id, const cv::Rect& box) {
  std::vector<cv::Point> points;
  for (int v = box.y; v < box.y + box.height; ++v)
    for (int u = box.x; u < box.x + box.width; ++u)
      if (components.at<int>(v, u) == id && labels.at<std::uint8_t>(v, u) != 0) points.emplace_back(u, v);
  std::vector<cv::Point> hull;
  cv::convexHull(points, hull);
  const double hull_area = cv::contourArea(hull) + 0.5 * cv::arcLength(hull, true) + 1.0;
  return static_cast<double>(points.size()) / hull_area;
}

}  // namespace

std::optional<MarkerDetection> MarkerDetector::detect(const cv::Mat& bgr) const {
  const cv::Mat labels = classify(bgr);
  // The seam between the two colours is blended (by the lens remap) into a
  // grey no class claims: pixels next to both colours join the halves into
  // one component, without merging separate objects of one colour.
  cv::Mat near_front, near_back;
  cv::dilate(labels == 1, near_front, cv::Mat());
  cv::dilate(labels == 2, near_back, cv::Mat());
  const cv::Mat joined = (labels > 0) | (near_front & near_back);
  cv::Mat components, stats, centroids;
  const int count = cv::connectedComponentsWithStats(joined, components, stats, centroids, 8, CV_32S);
  std::optional<MarkerDetection> best;
  for (int id = 1; id < count; ++id) {
    if (stats.at<int>(id, cv::CC_STAT_AREA) < params_.min_area_px) continue;
    const int u0 = stats.at<int>(id, cv::CC_STAT_LEFT), v0 = stats.at<int>(id, cv::CC_STAT_TOP);
    const int u1 = u0 + stats.at<int>(id, cv::CC_STAT_WIDTH), v1 = v0 + stats.at<int>(id, cv::CC_STAT_HEIGHT);
    Moments half[2];
    double transitions = 0.0;
    for (int v = v0; v < v1; ++v) {
      const auto* comp = components.ptr<int>(v);
      const auto* lab = labels.ptr<std::uint8_t>(v);
      for (int u = u0; u < u1; ++u) {
        if (comp[u] != id || lab[u] == 0) continue;
        half[lab[u] - 1].add(u, v);
        // A colour change within two pixels to the right or below: the marker's split line.
        if (lab[u] == 1) {
          bool change = false;
          for (int d = 1; d <= 2 && !change; ++d) {
            if (u + d < bgr.cols && lab[u + d] == 2) change = true;
            if (v + d < bgr.rows && labels.at<std::uint8_t>(v + d, u) == 2) change = true;
            if (u - d >= 0 && lab[u - d] == 2) change = true;
            if (v - d >= 0 && labels.at<std::uint8_t>(v - d, u) == 2) change = true;
          }
          transitions += change ? 1.0 : 0.0;
        }
      }
    }
    Moments all = half[0];
    all.add(half[1]);
    if (all.n < params_.min_area_px) continue;
    const double smaller = std::min(half[0].n, half[1].n) / all.n;
    if (smaller < params_.min_half_fraction) continue;
    const Eigen::Matrix2d cov = all.covariance();
    const Eigen::Vector2d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvalues();
    if (eig.x() <= 0.0 || std::sqrt(eig.y() / eig.x()) > params_.max_aspect_ratio) continue;
    const double fill = all.n / std::sqrt(cov.determinant());
    if (fill < params_.min_fill_ratio || fill > params_.max_fill_ratio) continue;
    const double diameter = 2.0 * std::sqrt(all.n / M_PI);
    // The halves' centroids of a split disc lie 4r / (3 pi) either side of
    // the centre, 0.42 diameters apart; separated colours, not mixed ones.
    const double separation = (half[0].mean() - half[1].mean()).norm() / diameter;
    if (separation < 0.2) continue;
    // The marker is convex (also when an image edge or a straight occluder
    // cuts it); two objects that touch in the image rarely are.
    if (solidity(labels, components, id, cv::Rect(u0, v0, u1 - u0, v1 - v0)) < params_.min_solidity) continue;
    // Front-colour pixels along the split line: about one diameter's worth
    // (seam pixels on the front side, counted once each).
    const double transition_score = std::min(1.0, transitions / (0.6 * diameter));
    const double balance_score = std::min(1.0, smaller / 0.35);
    const double shape_score = std::exp(-0.5 * std::pow((fill - 12.3) / 2.0, 2));
    const double confidence = transition_score * balance_score * shape_score;
    if (confidence < params_.min_confidence || (best && best->confidence >= confidence)) continue;
    best = MarkerDetection{all.mean(), diameter, confidence};
  }
  return best;
}

// The file holds the parameters and the colour table (the trees' answers),
// which is all detect() needs.
void MarkerDetector::save(const std::string& path) const {
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw world::InputError(path, 0, "", "a writable path for the marker detector");
  fs << "format" << "dsmcl_marker_detector_1";
  fs << "min_saturation" << params_.min_saturation << "min_value" << params_.min_value;
  fs << "min_area_px" << params_.min_area_px << "min_half_fraction" << params_.min_half_fraction;
  fs << "max_aspect_ratio" << params_.max_aspect_ratio << "min_fill_ratio" << params_.min_fill_ratio;
  fs << "max_fill_ratio" << params_.max_fill_ratio << "min_solidity" << params_.min_solidity;
  fs << "min_confidence" << params_.min_confidence;
  fs << "table" << cv::Mat(1, kTableSize, CV_8U, const_cast<std::uint8_t*>(table_.data()));
}

MarkerDetector MarkerDetector::load(const std::string& path) {
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception&) {
  }
  if (!fs.isOpened()) throw world::InputError(path, 0, "", "a marker detector file written by MarkerDetector::save");
  if (static_cast<std::string>(fs["format"]) != "dsmcl_marker_detector_1")
    throw world::InputError(path, 0, "format", "'dsmcl_marker_detector_1'");
  MarkerDetectorParams p;
  auto number = [&](const char* key, auto& out) {
    const cv::FileNode node = fs[key];
    if (!node.isReal() && !node.isInt()) throw world::InputError(path, 0, key, "a number");
    node >> out;
  };
  number("min_saturation", p.min_saturation);
  number("min_value", p.min_value);
  number("min_area_px", p.min_area_px);
  number("min_half_fraction", p.min_half_fraction);
  number("max_aspect_ratio", p.max_aspect_ratio);
  number("min_fill_ratio", p.min_fill_ratio);
  number("max_fill_ratio", p.max_fill_ratio);
  number("min_solidity", p.min_solidity);
  number("min_confidence", p.min_confidence);
  cv::Mat table;
  fs["table"] >> table;
  if (table.type() != CV_8U || table.total() != static_cast<std::size_t>(kTableSize))
    throw world::InputError(path, 0, "table", "a 1 x 262144 table of 8-bit classes");
  for (int i = 0; i < kTableSize; ++i)
    if (table.at<std::uint8_t>(i) > 2) throw world::InputError(path, 0, "table", "classes 0, 1 or 2");
  return MarkerDetector(p, std::vector<std::uint8_t>(table.begin<std::uint8_t>(), table.end<std::uint8_t>()));
}

}  // namespace cameras
