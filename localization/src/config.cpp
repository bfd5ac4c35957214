#include "localization/config.h"

#include <stdexcept>
#include <string>

#include "world/yaml_reader.h"

namespace localization {

namespace {

// Typed, range-checked getters: each failure names the key (world::InputError).
double get_positive(const world::YamlNode& n, const char* key, double fallback) {
  return n.has(key) ? world::positive(n[key]) : fallback;
}
double get_non_negative(const world::YamlNode& n, const char* key, double fallback) {
  return n.has(key) ? world::non_negative(n[key]) : fallback;
}
double get_in_range(const world::YamlNode& n, const char* key, double lo, double hi, double fallback) {
  return n.has(key) ? world::in_range(n[key], lo, hi) : fallback;
}
int get_int_at_least(const world::YamlNode& n, const char* key, int lo, int fallback) {
  if (!n.has(key)) return fallback;
  const world::YamlNode v = n[key];
  const int i = v.as_int();
  if (i < lo) v.fail("expected an integer >= " + std::to_string(lo) + ", got " + v.as_string());
  return i;
}
std::optional<world::YamlNode> section(const world::YamlNode& n, const char* key) {
  auto c = n.child(key);
  if (c) c->expect_map();
  return c;
}

void parse_motion(const world::YamlNode& n, OdometryMotionParams& m) {
  n.allow_only({"rotation_noise_from_rotation", "rotation_noise_from_translation", "translation_noise_from_translation",
                "translation_noise_from_rotation"});
  m.rotation_noise_from_rotation = get_non_negative(n, "rotation_noise_from_rotation", m.rotation_noise_from_rotation);
  m.rotation_noise_from_translation = get_non_negative(n, "rotation_noise_from_translation", m.rotation_noise_from_translation);
  m.translation_noise_from_translation =
      get_non_negative(n, "translation_noise_from_translation", m.translation_noise_from_translation);
  m.translation_noise_from_rotation = get_non_negative(n, "translation_noise_from_rotation", m.translation_noise_from_rotation);
}

void parse_likelihood_field(const world::YamlNode& n, LikelihoodFieldParams& p) {
  n.allow_only({"hit_weight", "random_weight", "hit_stddev", "max_obstacle_distance", "max_beams", "max_range"});
  p.hit_weight = get_in_range(n, "hit_weight", 0.0, 1.0, p.hit_weight);
  p.random_weight = get_in_range(n, "random_weight", 0.0, 1.0, p.random_weight);
  if (!(p.hit_weight + p.random_weight > 0.0)) n.fail("expected hit_weight + random_weight > 0");
  p.hit_stddev = get_positive(n, "hit_stddev", p.hit_stddev);
  p.max_obstacle_distance = get_positive(n, "max_obstacle_distance", p.max_obstacle_distance);
  p.max_beams = get_int_at_least(n, "max_beams", 0, p.max_beams);
  p.max_range = get_non_negative(n, "max_range", p.max_range);
}

void parse_beam(const world::YamlNode& n, BeamModelParams& p) {
  n.allow_only({"hit_weight", "short_weight", "max_weight", "random_weight", "hit_stddev", "short_decay", "max_beams",
                "max_range", "table_angles", "table_max_megabytes"});
  p.hit_weight = get_in_range(n, "hit_weight", 0.0, 1.0, p.hit_weight);
  p.short_weight = get_in_range(n, "short_weight", 0.0, 1.0, p.short_weight);
  p.max_weight = get_in_range(n, "max_weight", 0.0, 1.0, p.max_weight);
  p.random_weight = get_in_range(n, "random_weight", 0.0, 1.0, p.random_weight);
  if (!(p.hit_weight > 0.0)) n.fail("expected hit_weight > 0");
  p.hit_stddev = get_positive(n, "hit_stddev", p.hit_stddev);
  p.short_decay = get_positive(n, "short_decay", p.short_decay);
  p.max_beams = get_int_at_least(n, "max_beams", 0, p.max_beams);
  p.max_range = get_in_range(n, "max_range", 0.0, 65.5, p.max_range);
  p.table_angles = get_int_at_least(n, "table_angles", 8, p.table_angles);
  p.table_max_megabytes = get_positive(n, "table_max_megabytes", p.table_max_megabytes);
}

}  // namespace

MclConfig parse_mcl_config(const world::YamlNode& node) {
  node.allow_only({"name", "init", "min_particles", "max_particles", "update_min_d", "update_min_a", "laser_model",
                   "tempering_min_ess_fraction", "tempering_min_spread", "laser_likelihood_exponent", "threads", "motion", "likelihood_field", "beam", "resampling", "recovery", "kld", "cluster"});
  MclConfig c;
  c.min_particles = static_cast<std::size_t>(get_int_at_least(node, "min_particles", 1, static_cast<int>(c.min_particles)));
  c.max_particles = static_cast<std::size_t>(get_int_at_least(node, "max_particles", 1, static_cast<int>(c.max_particles)));
  // A maximum below the default floor (2000 since 2026-12-15) lowers the
  // floor with it, so configurations that set only max_particles still load.
  if (!node.has("min_particles")) c.min_particles = std::min(c.min_particles, c.max_particles);
  if (c.max_particles < c.min_particles) {
    (node.has("max_particles") ? node["max_particles"] : node)
        .fail("expected max_particles >= min_particles (" + std::to_string(c.min_particles) + ")");
  }
  c.update_min_d = get_non_negative(node, "update_min_d", c.update_min_d);
  c.update_min_a = get_non_negative(node, "update_min_a", c.update_min_a);
  if (node.has("laser_model")) {
    const world::YamlNode m = node["laser_model"];
    c.laser_model = m.as_string();
    if (c.laser_model != "likelihood_field" && c.laser_model != "beam")
      m.fail("expected 'likelihood_field' or 'beam', got '" + c.laser_model + "'");
  }
  c.tempering_min_ess_fraction = get_in_range(node, "tempering_min_ess_fraction", 0.0, 1.0, c.tempering_min_ess_fraction);
  c.tempering_min_spread = get_non_negative(node, "tempering_min_spread", c.tempering_min_spread);
  if (node.has("laser_likelihood_exponent")) {
    c.laser_likelihood_exponent = world::in_range(node["laser_likelihood_exponent"], 0.0, 1.0);
    if (c.laser_likelihood_exponent == 0.0) node["laser_likelihood_exponent"].fail("expected a number in (0, 1], got 0");
  }
  c.threads = get_int_at_least(node, "threads", 1, c.threads);
  if (c.threads > 64) node["threads"].fail("expected at most 64 threads");
  if (auto s = section(node, "motion")) parse_motion(*s, c.motion);
  if (auto s = section(node, "likelihood_field")) parse_likelihood_field(*s, c.likelihood_field);
  if (auto s = section(node, "beam")) parse_beam(*s, c.beam);
  if (auto s = section(node, "resampling")) {
    s->allow_only({"selective", "neff_fraction"});
    c.selective_resampling = s->get_bool("selective", c.selective_resampling);
    c.selective_resampling_fraction = get_in_range(*s, "neff_fraction", 0.0, 1.0, c.selective_resampling_fraction);
  }
  if (auto s = section(node, "recovery")) {
    s->allow_only({"alpha_slow", "alpha_fast", "random_fraction"});
    c.recovery.alpha_slow = get_in_range(*s, "alpha_slow", 0.0, 0.999, c.recovery.alpha_slow);
    c.recovery.alpha_fast = get_in_range(*s, "alpha_fast", 0.0, 0.999, c.recovery.alpha_fast);
    if (c.recovery.alpha_slow > 0.0 && c.recovery.alpha_fast > 0.0 && c.recovery.alpha_fast <= c.recovery.alpha_slow)
      s->fail("expected alpha_fast > alpha_slow (or either 0 to disable recovery)");
    c.recovery.random_fraction = get_in_range(*s, "random_fraction", 0.0, 0.5, c.recovery.random_fraction);
  }
  if (auto s = section(node, "kld")) {
    s->allow_only({"enabled", "error", "quantile", "bin_size_xy", "bin_size_theta"});
    c.kld.enabled = s->get_bool("enabled", c.kld.enabled);
    c.kld.error = get_positive(*s, "error", c.kld.error);
    c.kld.quantile = get_positive(*s, "quantile", c.kld.quantile);
    c.kld.bin_size_xy = get_positive(*s, "bin_size_xy", c.kld.bin_size_xy);
    c.kld.bin_size_theta = get_positive(*s, "bin_size_theta", c.kld.bin_size_theta);
  }
  if (auto s = section(node, "cluster")) {
    s->allow_only({"bin_size_xy", "bin_size_theta"});
    c.cluster_bin_size_xy = get_positive(*s, "bin_size_xy", c.cluster_bin_size_xy);
    c.cluster_bin_size_theta = get_positive(*s, "bin_size_theta", c.cluster_bin_size_theta);
  }
  return c;
}

void validate(const MclConfig& c) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("MclConfig: ") + what);
  };
  require(c.min_particles >= 1 && c.max_particles >= c.min_particles, "expected 1 <= min_particles <= max_particles");
  require(c.update_min_d >= 0.0 && c.update_min_a >= 0.0, "expected update_min_d, update_min_a >= 0");
  require(c.laser_model == "likelihood_field" || c.laser_model == "beam", "laser_model: expected likelihood_field or beam");
  require(c.threads >= 1, "threads: expected >= 1");
  require(c.tempering_min_ess_fraction >= 0 && c.tempering_min_ess_fraction <= 1, "tempering_min_ess_fraction: expected [0, 1]");
  require(c.tempering_min_spread >= 0, "tempering_min_spread: expected >= 0");
  require(c.laser_likelihood_exponent > 0 && c.laser_likelihood_exponent <= 1, "laser_likelihood_exponent: expected (0, 1]");
  const OdometryMotionParams& m = c.motion;
  require(m.rotation_noise_from_rotation >= 0 && m.rotation_noise_from_translation >= 0 &&
              m.translation_noise_from_translation >= 0 && m.translation_noise_from_rotation >= 0,
          "motion noise: expected >= 0");
  const LikelihoodFieldParams& l = c.likelihood_field;
  require(l.hit_weight >= 0 && l.random_weight >= 0 && l.hit_weight + l.random_weight > 0, "likelihood_field weights");
  require(l.hit_stddev > 0 && l.max_obstacle_distance > 0 && l.max_beams >= 0 && l.max_range >= 0,
          "likelihood_field: expected hit_stddev, max_obstacle_distance > 0, max_beams, max_range >= 0");
  const BeamModelParams& b = c.beam;
  require(b.hit_weight > 0 && b.short_weight >= 0 && b.max_weight >= 0 && b.random_weight >= 0, "beam weights");
  require(b.hit_stddev > 0 && b.short_decay > 0 && b.max_beams >= 0 && b.max_range >= 0 && b.max_range <= 65.5 &&
              b.table_angles >= 8 && b.table_max_megabytes > 0,
          "beam: parameter out of range");
  require(c.selective_resampling_fraction >= 0 && c.selective_resampling_fraction <= 1, "selective_resampling_fraction");
  const RecoveryParams& r = c.recovery;
  require(r.alpha_slow >= 0 && r.alpha_slow < 1 && r.alpha_fast >= 0 && r.alpha_fast < 1 && r.random_fraction >= 0 &&
              r.random_fraction < 1,
          "recovery: expected alphas and random_fraction in [0, 1)");
  require(c.kld.error > 0 && c.kld.quantile > 0 && c.kld.bin_size_xy > 0 && c.kld.bin_size_theta > 0, "kld");
  require(c.cluster_bin_size_xy > 0 && c.cluster_bin_size_theta > 0, "cluster bin sizes");
}

}  // namespace localization
