#include "scenarios/snapshot.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "world/map_canvas.h"

namespace scenarios {
namespace {

const cv::Scalar kParticle{200, 90, 20}, kTruth{0, 150, 0}, kEstimate{0, 0, 220}, kScan{0, 140, 255},
    kCamera{180, 60, 160}, kDetection{160, 0, 200}, kTruePath{90, 190, 90}, kEstPath{110, 110, 240},
    kNegative{120, 70, 60};

bool same_views(const std::vector<CameraView>& a, const std::vector<CameraView>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].id != b[i].id || a[i].floor_polygon != b[i].floor_polygon || a[i].on != b[i].on ||
        a[i].negative != b[i].negative)
      return false;
  return true;
}

void draw_views(world::MapCanvas& canvas, const std::vector<CameraView>& cameras) {
  for (const auto& cam : cameras)
    canvas.draw_polygon(cam.floor_polygon, cam.on ? (cam.negative ? kNegative : kCamera) : cv::Scalar(150, 150, 150),
                        1, true, cam.negative ? 0.35 : 0.18);
}

// A canvas of its own pixels.
world::MapCanvas copy_of(const world::MapCanvas& canvas) {
  world::MapCanvas copy = canvas;
  copy.image() = canvas.image().clone();
  return copy;
}

}  // namespace

cv::Mat draw_snapshot(const SnapshotInput& in, double ppm) { return SnapshotPainter(ppm).draw(in); }

const world::MapCanvas& SnapshotPainter::shared_layers(const SnapshotInput& in) {
  assert(in.map != nullptr);
  if (!still_.canvas || still_.map != in.map || still_.geometry != in.geometry) {
    still_.canvas.emplace(*in.map, ppm_);
    if (in.geometry) still_.canvas->draw_footprints(in.geometry->footprints());
    still_.map = in.map;
    still_.geometry = in.geometry;
    moment_.canvas.reset();
  }
  if (!moment_.canvas || !same_views(moment_.cameras, in.cameras) || moment_.has_truth != in.has_truth ||
      (in.has_truth && moment_.true_path != in.true_path)) {
    moment_.canvas.emplace(copy_of(*still_.canvas));
    draw_views(*moment_.canvas, in.cameras);
    if (in.has_truth) moment_.canvas->draw_path(in.true_path, kTruePath, 2);
    moment_.cameras = in.cameras;
    moment_.has_truth = in.has_truth;
    moment_.true_path = in.true_path;
  }
  return *moment_.canvas;
}

cv::Mat SnapshotPainter::draw(const SnapshotInput& in) {
  world::MapCanvas canvas = copy_of(shared_layers(in));
  bool any_negative = false;
  for (const auto& cam : in.cameras) any_negative = any_negative || cam.negative;
  canvas.draw_path(in.estimated_path, kEstPath, 1);

  // Particles: darker and larger the heavier, so the mode stands out.
  const double w_max = in.weights.empty() ? 1.0 : *std::max_element(in.weights.begin(), in.weights.end());
  std::vector<std::size_t> order(in.particles.size());
  std::iota(order.begin(), order.end(), 0);
  if (in.weights.size() == in.particles.size())
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return in.weights[a] < in.weights[b]; });
  for (std::size_t i : order) {
    const double rel = in.weights.size() == in.particles.size() && w_max > 0 ? in.weights[i] / w_max : 1.0;
    const double shade = 0.25 + 0.75 * std::sqrt(std::clamp(rel, 0.0, 1.0));
    const cv::Scalar& base = in.particle_color ? *in.particle_color : kParticle;
    const cv::Scalar c(255 - (255 - base[0]) * shade, 255 - (255 - base[1]) * shade, 255 - (255 - base[2]) * shade);
    canvas.draw_dot(in.particles[i], c, rel > 0.5 ? 2 : 1);
  }

  // A team's other robots under this one's marks: their particles and views.
  for (const TeammateLayer& t : in.teammates) {
    const cv::Scalar faint(255 - (255 - t.color[0]) * 0.6, 255 - (255 - t.color[1]) * 0.6,
                           255 - (255 - t.color[2]) * 0.6);
    for (const auto& p : t.particles) canvas.draw_dot(p, faint, 1);
    for (const auto& w : t.camera_wedges) canvas.draw_polygon(w, t.color, 1, true, 0.12);
    if (t.truth) canvas.draw_pose(*t.truth, t.color, 0.6, 2);
  }
  for (const auto& w : in.camera_wedges) canvas.draw_polygon(w, in.particle_color.value_or(kCamera), 1, true, 0.12);
  for (const auto& [from, to] : in.sightings) canvas.draw_line(from, to, kDetection, 2);

  if (in.scan) {
    for (std::size_t i = 0; i < in.scan->ranges.size(); ++i) {
      const double r = in.scan->ranges[i];
      if (!(r > in.scan->range_min && r < in.scan->range_max)) continue;
      const world::Pose2 sensor = in.estimate * in.scan->sensor_pose;
      const double a = in.scan->beam_angle(i);
      canvas.draw_point(sensor.transform_point({r * std::cos(a), r * std::sin(a)}), kScan, 1);
    }
  }
  for (const auto& d : in.detections) {
    canvas.draw_covariance(d.position, d.covariance, kDetection, 2.0, 2);
    canvas.draw_point(d.position, kDetection, 3);
  }
  if (in.has_truth) canvas.draw_pose(in.truth, kTruth, 0.6, 2);
  canvas.draw_covariance(in.estimate.translation(), in.estimate_covariance, kEstimate, 2.0, 1);
  canvas.draw_pose(in.estimate, kEstimate, 0.6, 2);

  std::vector<std::pair<std::string, cv::Scalar>> legend{{"particles", in.particle_color.value_or(kParticle)}};
  for (const TeammateLayer& t : in.teammates) legend.push_back({t.id + "'s particles and pose", t.color});
  if (!in.sightings.empty()) legend.push_back({"robot sighting", kDetection});
  if (in.has_truth) legend.push_back({"true pose", kTruth});
  legend.push_back({"estimate (2 sigma)", kEstimate});
  legend.push_back({"laser from estimate", kScan});
  legend.push_back({in.has_truth ? "true / estimated path" : "estimated path", in.has_truth ? kTruePath : kEstPath});
  if (!in.cameras.empty()) legend.push_back({"camera field of view", kCamera});
  if (any_negative) legend.push_back({"saw nothing (negative update)", kNegative});
  if (!in.detections.empty()) legend.push_back({"detection (2 sigma)", kDetection});
  canvas.draw_legend(legend, 30);  // below the title bar
  canvas.draw_scale_bar();
  char header[256];
  const double err = (in.estimate.translation() - in.truth.translation()).norm();
  if (in.has_truth)
    std::snprintf(header, sizeof header, "%s   t = %.1f s   %zu particles   error %.2f m", in.title.c_str(), in.t,
                  in.particles.size(), err);
  else
    std::snprintf(header, sizeof header, "%s   t = %.1f s   %zu particles", in.title.c_str(), in.t,
                  in.particles.size());
  cv::Mat& img = canvas.image();
  cv::rectangle(img, {0, 0}, {img.cols, 22}, {255, 255, 255}, cv::FILLED);
  canvas.draw_text(header, {6, 16}, 0.5);
  return img;
}

}  // namespace scenarios
