#include "localization/config.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "world/yaml_reader.h"

namespace localization {

namespace {

// ---- Reading: types and unknown keys only; every range is validate()'s. ----

void read_double(const world::YamlNode& n, const char* key, double& out) {
  if (n.has(key)) out = n[key].as_double();
}
void read_int(const world::YamlNode& n, const char* key, int& out) {
  if (n.has(key)) out = n[key].as_int();
}
// A count: an integer that fits std::size_t (negative is a type error here,
// the lower bound is validate()'s).
void read_count(const world::YamlNode& n, const char* key, std::size_t& out) {
  if (!n.has(key)) return;
  const world::YamlNode v = n[key];
  const int i = v.as_int();
  if (i < 0) v.fail("expected a whole number, got " + v.as_string());
  out = static_cast<std::size_t>(i);
}

// A section's keys and the fields they fill: the one list of its keys.
using Field = std::variant<double*, int*, bool*>;
void read_section(const world::YamlNode& root, const char* name,
                  std::initializer_list<std::pair<const char*, Field>> fields) {
  const auto n = root.child(name);
  if (!n) return;
  n->expect_map();
  std::vector<std::string> keys;
  for (const auto& f : fields) keys.push_back(f.first);
  n->allow_only(keys);
  for (const auto& [key, field] : fields) {
    if (auto* d = std::get_if<double*>(&field)) read_double(*n, key, **d);
    if (auto* i = std::get_if<int*>(&field)) read_int(*n, key, **i);
    if (auto* b = std::get_if<bool*>(&field)) **b = n->get_bool(key, **b);
  }
}

// A ConfigError as an InputError at the key it names (`rest`, a key path
// below `at`), or (a key the file does not have: a default that conflicts
// with a given value) at the nearest enclosing mapping, naming the key.
// Recursive, not a loop: assigning a YamlNode would write through to the
// shared YAML tree (yaml_reader.h).
[[noreturn]] void fail_at(const world::YamlNode& at, const std::string& rest, const std::string& expected) {
  if (!rest.empty()) {
    const auto dot = rest.find('.');
    const std::string head = rest.substr(0, dot);
    if (at.is_map() && at.has(head)) fail_at(at[head], dot == std::string::npos ? "" : rest.substr(dot + 1), expected);
  }
  at.fail(rest.empty() ? expected : "'" + rest + "' (default): " + expected);
}

// ---- Validation: the one place each range is written down. ----

std::string number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
void require(bool ok, const char* key, const std::string& expected) {
  if (!ok) throw ConfigError(key, expected);
}
void positive(double v, const char* key) { require(v > 0.0, key, "expected a number > 0, got " + number(v)); }
void non_negative(double v, const char* key) { require(v >= 0.0, key, "expected a number >= 0, got " + number(v)); }
void in_range(double v, double lo, double hi, const char* key) {
  require(v >= lo && v <= hi, key, "expected a number in [" + number(lo) + ", " + number(hi) + "], got " + number(v));
}
void in_range_open_above(double v, double lo, double hi, const char* key) {
  require(v >= lo && v < hi, key, "expected a number in [" + number(lo) + ", " + number(hi) + "), got " + number(v));
}
void int_in_range(long long v, long long lo, long long hi, const char* key) {
  require(v >= lo && v <= hi, key,
          "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
}
void int_at_least(long long v, long long lo, const char* key) {
  require(v >= lo, key, "expected an integer >= " + std::to_string(lo) + ", got " + std::to_string(v));
}

}  // namespace

ConfigError::ConfigError(std::string key, std::string expected)
    : std::invalid_argument("MclConfig: " + key + ": " + expected), key_(std::move(key)), expected_(std::move(expected)) {}

MclConfig parse_mcl_config(const world::YamlNode& node) {
  // name, init, camera_detections and robot_detections belong to the scenario's localizer entry (scenarios/).
  node.allow_only({"name", "init", "camera_detections", "robot_detections", "min_particles", "max_particles",
                   "update_min_d", "update_min_a", "laser_model",
                   "tempering_min_ess_fraction", "tempering_min_spread", "laser_likelihood_exponent", "threads",
                   "motion", "likelihood_field", "beam", "resampling", "recovery", "odometry_check", "kld", "cluster"});
  MclConfig c;
  read_count(node, "min_particles", c.min_particles);
  read_count(node, "max_particles", c.max_particles);
  // The coupling (README, min_particles): an absent min_particles is
  // min(2000, max_particles), so a file that sets only a small maximum
  // loads. A config built in code gets no such help (validate() says so).
  if (!node.has("min_particles")) c.min_particles = std::min(c.min_particles, c.max_particles);
  read_double(node, "update_min_d", c.update_min_d);
  read_double(node, "update_min_a", c.update_min_a);
  if (node.has("laser_model")) c.laser_model = node["laser_model"].as_string();
  read_double(node, "tempering_min_ess_fraction", c.tempering_min_ess_fraction);
  read_double(node, "tempering_min_spread", c.tempering_min_spread);
  read_double(node, "laser_likelihood_exponent", c.laser_likelihood_exponent);
  read_int(node, "threads", c.threads);
  OdometryMotionParams& m = c.motion;
  read_section(node, "motion", {{"rotation_noise_from_rotation", &m.rotation_noise_from_rotation},
                                {"rotation_noise_from_translation", &m.rotation_noise_from_translation},
                                {"translation_noise_from_translation", &m.translation_noise_from_translation},
                                {"translation_noise_from_rotation", &m.translation_noise_from_rotation}});
  LikelihoodFieldParams& l = c.likelihood_field;
  read_section(node, "likelihood_field", {{"hit_weight", &l.hit_weight}, {"random_weight", &l.random_weight},
                                          {"hit_stddev", &l.hit_stddev},
                                          {"max_obstacle_distance", &l.max_obstacle_distance},
                                          {"max_beams", &l.max_beams}, {"max_range", &l.max_range},
                                          {"tracking_hit_stddev", &l.tracking_hit_stddev},
                                          {"tracking_random_weight", &l.tracking_random_weight},
                                          {"tracking_min_ess_fraction", &l.tracking_min_ess_fraction}});
  BeamModelParams& b = c.beam;
  read_section(node, "beam", {{"hit_weight", &b.hit_weight}, {"short_weight", &b.short_weight},
                              {"max_weight", &b.max_weight}, {"random_weight", &b.random_weight},
                              {"hit_stddev", &b.hit_stddev}, {"short_decay", &b.short_decay},
                              {"max_beams", &b.max_beams}, {"max_range", &b.max_range},
                              {"table_angles", &b.table_angles}, {"table_max_megabytes", &b.table_max_megabytes}});
  read_section(node, "resampling",
               {{"selective", &c.selective_resampling}, {"neff_fraction", &c.selective_resampling_fraction}});
  RecoveryParams& r = c.recovery;
  read_section(node, "recovery",
               {{"alpha_slow", &r.alpha_slow}, {"alpha_fast", &r.alpha_fast}, {"random_fraction", &r.random_fraction},
                {"occlusion_margin", &r.occlusion_margin}});
  OdometryCheckParams& oc = c.odometry_check;
  read_section(node, "odometry_check",
               {{"enabled", &oc.enabled}, {"trigger_drop", &oc.trigger_drop}, {"accept_drop", &oc.accept_drop}, {"margin_xy", &oc.margin_xy},
                {"margin_theta", &oc.margin_theta}, {"min_log_ratio", &oc.min_log_ratio}});
  KldParams& k = c.kld;
  read_section(node, "kld", {{"enabled", &k.enabled}, {"error", &k.error}, {"quantile", &k.quantile},
                             {"bin_size_xy", &k.bin_size_xy}, {"bin_size_theta", &k.bin_size_theta}});
  read_section(node, "cluster",
               {{"bin_size_xy", &c.cluster_bin_size_xy}, {"bin_size_theta", &c.cluster_bin_size_theta}});
  try {
    validate(c);
  } catch (const ConfigError& e) {
    fail_at(node, e.key(), e.expected());
  }
  return c;
}

void validate(const MclConfig& c) {
  // Keys are the YAML key paths (README), so the loader can point at the line.
  int_at_least(static_cast<long long>(c.min_particles), 1, "min_particles");
  // Ten million particles take about 1 GB with their tables and seconds per
  // update; more is a typo, not an allocation to attempt.
  require(c.max_particles <= 10000000, "max_particles",
          "expected at most 10000000 particles, got " + std::to_string(c.max_particles));
  require(c.max_particles >= c.min_particles, "max_particles",
          "expected max_particles >= min_particles (" + std::to_string(c.min_particles) +
              "); min_particles defaults to 2000, and only the YAML loader lowers an absent min_particles to "
              "max_particles: set both to go below 2000");
  non_negative(c.update_min_d, "update_min_d");
  non_negative(c.update_min_a, "update_min_a");
  require(c.laser_model == "likelihood_field" || c.laser_model == "beam", "laser_model",
          "expected 'likelihood_field' or 'beam', got '" + c.laser_model + "'");
  in_range(c.tempering_min_ess_fraction, 0.0, 1.0, "tempering_min_ess_fraction");
  non_negative(c.tempering_min_spread, "tempering_min_spread");
  require(c.laser_likelihood_exponent > 0.0 && c.laser_likelihood_exponent <= 1.0, "laser_likelihood_exponent",
          "expected a number in (0, 1], got " + number(c.laser_likelihood_exponent));
  // 64: a guard against a typo starting hundreds of threads (results are
  // identical for any count, so more threads than cores only costs).
  int_in_range(c.threads, 1, 64, "threads");

  const OdometryMotionParams& m = c.motion;
  non_negative(m.rotation_noise_from_rotation, "motion.rotation_noise_from_rotation");
  non_negative(m.rotation_noise_from_translation, "motion.rotation_noise_from_translation");
  non_negative(m.translation_noise_from_translation, "motion.translation_noise_from_translation");
  non_negative(m.translation_noise_from_rotation, "motion.translation_noise_from_rotation");

  const LikelihoodFieldParams& l = c.likelihood_field;
  in_range(l.hit_weight, 0.0, 1.0, "likelihood_field.hit_weight");
  in_range(l.random_weight, 0.0, 1.0, "likelihood_field.random_weight");
  require(l.hit_weight + l.random_weight > 0.0, "likelihood_field", "expected hit_weight + random_weight > 0");
  positive(l.hit_stddev, "likelihood_field.hit_stddev");
  positive(l.max_obstacle_distance, "likelihood_field.max_obstacle_distance");
  int_at_least(l.max_beams, 0, "likelihood_field.max_beams");
  non_negative(l.max_range, "likelihood_field.max_range");
  non_negative(l.tracking_hit_stddev, "likelihood_field.tracking_hit_stddev");
  in_range(l.tracking_random_weight, 0.0, 1.0, "likelihood_field.tracking_random_weight");
  in_range(l.tracking_min_ess_fraction, 0.0, 1.0, "likelihood_field.tracking_min_ess_fraction");
  require(l.tracking_hit_stddev == 0.0 || l.hit_weight + l.tracking_random_weight > 0.0, "likelihood_field",
          "expected hit_weight + tracking_random_weight > 0");

  const BeamModelParams& b = c.beam;
  in_range(b.hit_weight, 0.0, 1.0, "beam.hit_weight");
  require(b.hit_weight > 0.0, "beam.hit_weight", "expected hit_weight > 0");
  in_range(b.short_weight, 0.0, 1.0, "beam.short_weight");
  in_range(b.max_weight, 0.0, 1.0, "beam.max_weight");
  in_range(b.random_weight, 0.0, 1.0, "beam.random_weight");
  positive(b.hit_stddev, "beam.hit_stddev");
  positive(b.short_decay, "beam.short_decay");
  int_at_least(b.max_beams, 0, "beam.max_beams");
  // 65.5 m: the expected-range table stores millimetres in 16 bits (RayTable).
  in_range(b.max_range, 0.0, 65.5, "beam.max_range");
  int_at_least(b.table_angles, 8, "beam.table_angles");
  positive(b.table_max_megabytes, "beam.table_max_megabytes");

  in_range(c.selective_resampling_fraction, 0.0, 1.0, "resampling.neff_fraction");

  const RecoveryParams& r = c.recovery;
  in_range_open_above(r.alpha_slow, 0.0, 1.0, "recovery.alpha_slow");
  in_range_open_above(r.alpha_fast, 0.0, 1.0, "recovery.alpha_fast");
  require(r.alpha_slow == 0.0 || r.alpha_fast == 0.0 || r.alpha_fast > r.alpha_slow, "recovery.alpha_fast",
          "expected alpha_fast > alpha_slow (or either 0 to disable recovery)");
  // At most half: "a few random samples" (the paper); above that the random
  // samples would outnumber the resampled ones at every step.
  in_range(r.random_fraction, 0.0, 0.5, "recovery.random_fraction");
  non_negative(r.occlusion_margin, "recovery.occlusion_margin");

  const OdometryCheckParams& oc = c.odometry_check;
  positive(oc.trigger_drop, "odometry_check.trigger_drop");
  require(oc.accept_drop >= oc.trigger_drop, "odometry_check.accept_drop",
          "expected accept_drop >= trigger_drop (" + number(oc.trigger_drop) + "), got " + number(oc.accept_drop));
  non_negative(oc.margin_xy, "odometry_check.margin_xy");
  in_range(oc.margin_theta, 0.0, M_PI, "odometry_check.margin_theta");
  non_negative(oc.min_log_ratio, "odometry_check.min_log_ratio");

  positive(c.kld.error, "kld.error");
  positive(c.kld.quantile, "kld.quantile");
  positive(c.kld.bin_size_xy, "kld.bin_size_xy");
  positive(c.kld.bin_size_theta, "kld.bin_size_theta");
  positive(c.cluster_bin_size_xy, "cluster.bin_size_xy");
  positive(c.cluster_bin_size_theta, "cluster.bin_size_theta");
}

}  // namespace localization
