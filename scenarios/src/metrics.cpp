#include "scenarios/metrics.h"

#include <algorithm>
#include <cmath>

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
    // Walk back from the end of the segment while the error stays low.
    std::size_t first_good = end;
    while (first_good > begin && rows[first_good - 1].error_m < threshold) --first_good;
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

}  // namespace scenarios
