#pragma once
// Every parameter of the particle filter, with defaults chosen for real logs
// (amcl's likelihood_field_prob tuning), and the strict YAML loader next to
// it. Keys are documented in localization/README.md.

#include <cstdint>
#include <stdexcept>
#include <string>

#include "localization/motion/odometry_model.h"
#include "localization/sensor/beam_model.h"
#include "localization/sensor/likelihood_field.h"

namespace world {
class YamlNode;
}

namespace localization {

struct KldParams {
  bool enabled = true;          // adapt the particle count between min and max
  double error = 0.05;          // epsilon: bound on the KL divergence between sample set and posterior
  double quantile = 2.33;       // z: upper standard normal quantile of the bound's confidence (2.33 = 99%)
  double bin_size_xy = 0.5;     // metres, histogram bin along x and y
  double bin_size_theta = 0.1745329251994;  // radians (10 degrees), histogram bin along theta
};

struct RecoveryParams {
  // Augmented MCL (Probabilistic Robotics 8.3.5, Table 8.3); 0 disables.
  double alpha_slow = 0.001;  // smoothing rate of the long-term average likelihood, per update
  double alpha_fast = 0.1;    // smoothing rate of the short-term average likelihood, per update
  // A fixed share of uniform random samples at every resampling (the paper's
  // "a few random samples"); 0 disables.
  double random_fraction = 0.0;
  // Metres: with the likelihood field, while one compact hypothesis is
  // tracked, the beams ending more than this short of the map's range at its
  // mean (a crowd, furniture the map lacks) are left out of the averages
  // above, so that occlusion alone does not read as a kidnapping, and out of
  // the odometry check's comparison where they are short at both motions'
  // poses. 0: every beam counts. With the tracking field
  // (LikelihoodFieldParams::tracking_hit_stddev) it is what reaches issue
  // 16's UoB target with these defaults; with the default field alone it
  // does not help (localization/README.md "A crowd is not a kidnapping").
  double occlusion_margin = 0.3;
};

// Odometry that lies (issue 16): when a scan's likelihood collapses right
// after a motion update, the laser's own motion hypothesis (a scan-to-map
// search around the estimate before the motion) is weighed against the
// odometry's, and replaces it when it explains the scan as well as the
// recent scans were explained and far better than the odometry does.
// localization/README.md "Odometry that lies" has the evidence.
struct OdometryCheckParams {
  bool enabled = true;
  // Nats per beam: a scan whose per-beam log marginal falls this far below
  // the moving average of the recent updates' (rate 0.1 per update) starts
  // the check (Intel log, fault free: 2% of the updates fall 0.2 below,
  // none 0.55)...
  double trigger_drop = 0.2;
  // ...and the laser's hypothesis is taken only when it comes back to within
  // this of that average: as well explained as the recent scans were.
  double accept_drop = 0.5;
  // The search window around the estimate before the motion: the odometry's
  // path since the update (the sum of its increments' lengths, which a sign
  // flip does not change) plus this (metres), its summed turns plus this
  // (radians): it holds the reported motion, its opposite, any mix of the
  // two and no motion at all.
  double margin_xy = 0.3;
  double margin_theta = 0.3;
  // Nats: the laser's hypothesis replaces the odometry's only when its
  // marginal likelihood is larger by this (log prior odds of a fault,
  // 4.6 = 1 in 100).
  double min_log_ratio = 4.6;
};

struct MclConfig {
  // KLD lower bound (with KLD off the count stays at max_particles). The YAML
  // loader sets an absent min_particles to min(2000, max_particles), so a
  // file with only `max_particles: 800` loads; a config built in code must
  // lower both.
  std::size_t min_particles = 2000;
  std::size_t max_particles = 20000;  // KLD upper bound; the count after initialization
  double update_min_d = 0.15;  // metres of odometric travel before the next filter update
  double update_min_a = 0.15;  // radians of odometric turn before the next filter update
  std::string laser_model = "likelihood_field";  // "likelihood_field" | "beam"
  // Likelihood tempering: when a scan's full likelihood would leave an
  // effective sample size below tempering_min_ess_fraction * count, its
  // log-likelihoods are scaled by the largest factor in (0, 1] that keeps
  // that size (0 disables). Beams are not independent and 60 of them make a
  // likelihood far narrower than a global particle cloud can sample; without
  // this, global localization locks onto the few particles that happen to
  // fit best. Office test, 20 seeds, 20 000 particles: 5 converge without
  // tempering, 14 at 0.05, 20 at 0.5 (and 38 of seeds 20-59).
  double tempering_min_ess_fraction = 0.5;
  // ...but only while the filter is not tracking one hypothesis: its heaviest
  // cluster holds under 90% of the weight, or that cluster's position spread
  // sqrt(var x + var y) is at least this (metres; 0 tempers always). While
  // tracking with poor odometry, tempering threw away evidence the filter
  // needed: Intel lab log, position RMSE 0.29 m tempered always, 0.07 m not.
  double tempering_min_spread = 1.0;
  // Every scan's log-likelihood is multiplied by this (in (0, 1]): the beams
  // of one scan are correlated (and successive scans overlap), so their
  // product overstates the evidence. 1 keeps the full product.
  double laser_likelihood_exponent = 1.0;
  OdometryMotionParams motion;
  LikelihoodFieldParams likelihood_field;
  BeamModelParams beam;
  // Resample only when the effective sample size falls below
  // selective_resampling_fraction * count (Doucet); otherwise every update.
  bool selective_resampling = false;
  double selective_resampling_fraction = 0.5;
  RecoveryParams recovery;
  OdometryCheckParams odometry_check;
  KldParams kld;
  double cluster_bin_size_xy = 0.5;            // metres, bins joined into clusters when adjacent
  double cluster_bin_size_theta = 0.5235987756;  // radians (30 degrees)
  int threads = 1;  // sensor update threads, 1 to 64; results are identical for any count
};

// What validate() found wrong: the key as written in YAML
// ("recovery.random_fraction") and what was expected ("expected a number in
// [0, 0.5], got 0.7").
class ConfigError : public std::invalid_argument {
 public:
  ConfigError(std::string key, std::string expected);
  const std::string& key() const { return key_; }
  const std::string& expected() const { return expected_; }

 private:
  std::string key_;
  std::string expected_;
};

// The one check of a config, built in code or read from YAML: every range
// and every rule between fields. Throws ConfigError for the first field out
// of range (Mcl's constructor calls it).
void validate(const MclConfig& config);

// Reads one localizer's mapping into an MclConfig, then validates it with
// validate() above; `name`, `init` and `camera_detections` may be present and are ignored
// (scenarios::parse_localizer reads them). Unknown keys, wrong types and
// values validate() rejects throw world::InputError naming file, line and key.
MclConfig parse_mcl_config(const world::YamlNode& node);

}  // namespace localization
