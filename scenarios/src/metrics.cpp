#include "scenarios/metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "world/distance_field.h"

namespace scenarios {

LocalizerSummary summarize(const std::vector<MetricsRow>& rows, const std::vector<double>& kidnaps_s,
                           double threshold) {
  LocalizerSummary s;
  if (rows.empty()) return s;
  std::vector<double> cuts = kidnaps_s;
  std::sort(cuts.begin(), cuts.end());
  double sq = 0.0, sq_heading = 0.0, particles = 0.0;
  std::size_t n_after = 0;
  std::size_t begin = 0;
  for (std::size_t seg = 0; seg <= cuts.size(); ++seg) {
    const double seg_end = seg < cuts.size() ? cuts[seg] : INFINITY;
    std::size_t end = begin;
    while (end < rows.size() && rows[end].t < seg_end) ++end;
    // Walk back from the end of the segment while the error stays low. A
    // lone row above the threshold between two below it (one estimate that
    // jumped for one update) does not end the stretch: on the Intel log one
    // such row at 2539 s of 2700 made a filter that had converged at 51 s
    // read "converged at 2543 s". The row still counts in the RMSE.
    auto low = [&](std::size_t i) { return rows[i].error_m < threshold; };
    std::size_t first_good = end;
    while (first_good > begin) {
      const std::size_t i = first_good - 1;
      const bool lone_excursion = i + 1 < end && i > begin && low(i - 1);  // row i + 1 is already in the stretch
      if (!low(i) && !lone_excursion) break;
      --first_good;
    }
    std::optional<double> converged;
    if (first_good < end) {
      converged = rows[first_good].t;
      for (std::size_t i = first_good; i < end; ++i) {
        sq += rows[i].error_m * rows[i].error_m;
        sq_heading += rows[i].error_theta_deg * rows[i].error_theta_deg;
        ++n_after;
      }
    }
    if (seg == 0)
      s.converged_at_s = converged;
    else
      s.recoveries.push_back({cuts[seg - 1], converged});
    begin = end;
  }
  for (const auto& r : rows) particles += static_cast<double>(r.particles);
  s.final_error_m = rows.back().error_m;
  s.mean_particles = particles / static_cast<double>(rows.size());
  if (n_after > 0) {
    s.rmse_after_convergence_m = std::sqrt(sq / n_after);
    s.heading_rmse_after_convergence_deg = std::sqrt(sq_heading / n_after);
  }
  return s;
}

namespace {

std::optional<double> mean_of_finite(const std::vector<double>& v, std::size_t begin) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = begin; i < v.size(); ++i)
    if (std::isfinite(v[i])) sum += v[i], ++n;
  if (n == 0) return std::nullopt;
  return sum / static_cast<double>(n);
}

}  // namespace

// Share of the scan's valid beams that end within 0.1 m of an obstacle of
// the map when cast from `pose`: a fit measure that needs no reference pose.
namespace {

// cos and sin of a scan's beam angles, for the scans of one laser: every
// scan of a run has the same angles, and each localizer scores each scan.
struct BeamDirections {
  double angle_min = NAN, angle_increment = NAN;
  std::vector<double> cos, sin;

  void follow(const world::LaserScan& scan) {
    if (scan.angle_min == angle_min && scan.angle_increment == angle_increment && cos.size() == scan.ranges.size())
      return;
    angle_min = scan.angle_min;
    angle_increment = scan.angle_increment;
    cos.resize(scan.ranges.size());
    sin.resize(scan.ranges.size());
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      const double a = scan.beam_angle(i);
      const double c = std::cos(a), s = std::sin(a);
      cos[i] = c;
      sin[i] = s;
    }
  }
};

}  // namespace

double beams_within_10cm(const world::DistanceField& field, const world::LaserScan& scan, const world::Pose2& pose) {
  thread_local BeamDirections directions;
  directions.follow(scan);
  const world::Pose2 sensor = pose * scan.sensor_pose;
  // sensor.transform_point written out, its cos and sin taken once.
  const double c = std::cos(sensor.theta), s = std::sin(sensor.theta);
  std::size_t valid = 0, near = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!(r > scan.range_min && r < scan.range_max)) continue;
    ++valid;
    const double px = r * directions.cos[i], py = r * directions.sin[i];
    const Eigen::Vector2d end(sensor.x + c * px - s * py, sensor.y + s * px + c * py);
    // The field is float: 2 cells (0.1 m) reads 0.10000000149, so compare with a margin.
    near += field.distance(end) <= 0.1 + 1e-6;
  }
  return valid ? static_cast<double>(near) / valid : NAN;
}

FitFigures summarize_fit(const std::vector<double>& t, const std::vector<double>& fit,
                         const std::vector<bool>& confident) {
  FitFigures f;
  f.whole_run = mean_of_finite(fit, 0);
  // Walk back from the last scan while the estimate stays confident.
  std::size_t first = confident.size();
  while (first > 0 && confident[first - 1]) --first;
  if (first < confident.size()) {
    f.confident_from_s = t[first];
    f.after_convergence = mean_of_finite(fit, first);
  }
  return f;
}

}  // namespace scenarios
