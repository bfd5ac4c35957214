#include "localization/config.h"

#include <gtest/gtest.h>

#include "world/input_error.h"
#include "world/yaml_reader.h"

namespace localization {
namespace {

MclConfig parse(const std::string& text) { return parse_mcl_config(world::YamlNode::load_string(text, "test.yaml")); }

void expect_error(const std::string& text, const std::string& key, int line) {
  try {
    parse(text);
    FAIL() << "no error for: " << text;
  } catch (const world::InputError& e) {
    EXPECT_NE(e.key().find(key), std::string::npos) << "key " << e.key() << " in " << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.file(), "test.yaml");
  }
}

TEST(MclConfigYaml, ASmallMaximumLowersTheDefaultFloor) {
  EXPECT_EQ(parse("max_particles: 800\n").min_particles, 800u);
  EXPECT_EQ(parse("max_particles: 800\n").max_particles, 800u);
  EXPECT_EQ(parse("max_particles: 5000\n").min_particles, 2000u);
}

TEST(MclConfigYaml, EmptyMappingGivesDefaults) {
  const MclConfig c = parse("{}");
  EXPECT_EQ(c.min_particles, 2000u);
  EXPECT_EQ(c.max_particles, 20000u);
  EXPECT_EQ(c.laser_model, "likelihood_field");
  EXPECT_EQ(c.likelihood_field.max_beams, 60);
  EXPECT_NO_THROW(validate(c));
}

TEST(MclConfigYaml, ReadsEveryKeyAndIgnoresNameAndInit) {
  const MclConfig c = parse(R"(name: laser_only
init: {type: global}
min_particles: 100
max_particles: 2000
update_min_d: 0.2
update_min_a: 0.3
laser_model: beam
tempering_min_ess_fraction: 0.25
tempering_min_spread: 2.5
laser_likelihood_exponent: 0.5
threads: 2
motion: {rotation_noise_from_rotation: 0.2, rotation_noise_from_translation: 0.3,
         translation_noise_from_translation: 0.4, translation_noise_from_rotation: 0.5}
likelihood_field: {hit_weight: 0.9, random_weight: 0.1, hit_stddev: 0.2, max_obstacle_distance: 1.5, max_beams: 30, max_range: 6}
beam: {hit_weight: 0.7, short_weight: 0.1, max_weight: 0.1, random_weight: 0.1, hit_stddev: 0.3, short_decay: 0.2,
       max_beams: 40, max_range: 7, table_angles: 180, table_max_megabytes: 50}
resampling: {selective: true, neff_fraction: 0.4}
recovery: {alpha_slow: 0.002, alpha_fast: 0.2, random_fraction: 0.01, occlusion_margin: 0.4}
odometry_check: {enabled: false, trigger_drop: 0.3, accept_drop: 0.6, margin_xy: 0.4, margin_theta: 0.2, min_log_ratio: 3}
kld: {enabled: false, error: 0.02, quantile: 3, bin_size_xy: 0.25, bin_size_theta: 0.2}
cluster: {bin_size_xy: 0.3, bin_size_theta: 0.4}
)");
  // Every key of the file above, each set to a value unlike its default.
  EXPECT_EQ(c.min_particles, 100u);
  EXPECT_EQ(c.max_particles, 2000u);
  EXPECT_EQ(c.update_min_d, 0.2);
  EXPECT_EQ(c.update_min_a, 0.3);
  EXPECT_EQ(c.laser_model, "beam");
  EXPECT_EQ(c.tempering_min_ess_fraction, 0.25);
  EXPECT_EQ(c.tempering_min_spread, 2.5);
  EXPECT_EQ(c.laser_likelihood_exponent, 0.5);
  EXPECT_EQ(c.threads, 2);
  EXPECT_EQ(c.motion.rotation_noise_from_rotation, 0.2);
  EXPECT_EQ(c.motion.rotation_noise_from_translation, 0.3);
  EXPECT_EQ(c.motion.translation_noise_from_translation, 0.4);
  EXPECT_EQ(c.motion.translation_noise_from_rotation, 0.5);
  EXPECT_EQ(c.likelihood_field.hit_weight, 0.9);
  EXPECT_EQ(c.likelihood_field.random_weight, 0.1);
  EXPECT_EQ(c.likelihood_field.hit_stddev, 0.2);
  EXPECT_EQ(c.likelihood_field.max_obstacle_distance, 1.5);
  EXPECT_EQ(c.likelihood_field.max_beams, 30);
  EXPECT_EQ(c.likelihood_field.max_range, 6.0);
  EXPECT_EQ(c.beam.hit_weight, 0.7);
  EXPECT_EQ(c.beam.short_weight, 0.1);
  EXPECT_EQ(c.beam.max_weight, 0.1);
  EXPECT_EQ(c.beam.random_weight, 0.1);
  EXPECT_EQ(c.beam.hit_stddev, 0.3);
  EXPECT_EQ(c.beam.short_decay, 0.2);
  EXPECT_EQ(c.beam.max_beams, 40);
  EXPECT_EQ(c.beam.max_range, 7.0);
  EXPECT_EQ(c.beam.table_angles, 180);
  EXPECT_EQ(c.beam.table_max_megabytes, 50.0);
  EXPECT_TRUE(c.selective_resampling);
  EXPECT_EQ(c.selective_resampling_fraction, 0.4);
  EXPECT_EQ(c.recovery.alpha_slow, 0.002);
  EXPECT_EQ(c.recovery.alpha_fast, 0.2);
  EXPECT_EQ(c.recovery.random_fraction, 0.01);
  EXPECT_EQ(c.recovery.occlusion_margin, 0.4);
  EXPECT_FALSE(c.odometry_check.enabled);
  EXPECT_EQ(c.odometry_check.trigger_drop, 0.3);
  EXPECT_EQ(c.odometry_check.accept_drop, 0.6);
  EXPECT_EQ(c.odometry_check.margin_xy, 0.4);
  EXPECT_EQ(c.odometry_check.margin_theta, 0.2);
  EXPECT_EQ(c.odometry_check.min_log_ratio, 3.0);
  EXPECT_FALSE(c.kld.enabled);
  EXPECT_EQ(c.kld.error, 0.02);
  EXPECT_EQ(c.kld.quantile, 3.0);
  EXPECT_EQ(c.kld.bin_size_xy, 0.25);
  EXPECT_EQ(c.kld.bin_size_theta, 0.2);
  EXPECT_EQ(c.cluster_bin_size_xy, 0.3);
  EXPECT_EQ(c.cluster_bin_size_theta, 0.4);
  EXPECT_NO_THROW(validate(c));
}

TEST(MclConfigYaml, UnknownKeysNamedWithTheirLine) {
  expect_error("min_particles: 10\nmax_particls: 20\n", "max_particls", 2);
  expect_error("kld:\n  eror: 0.1\n", "kld.eror", 2);
}

TEST(MclConfigYaml, WrongTypesAndRanges) {
  expect_error("min_particles: many\n", "min_particles", 1);
  expect_error("min_particles: 0\n", "min_particles", 1);
  expect_error("likelihood_field:\n  hit_stddev: -0.1\n", "likelihood_field.hit_stddev", 2);
  expect_error("laser_model: sonar\n", "laser_model", 1);
  expect_error("min_particles: 600\nmax_particles: 500\n", "max_particles", 2);
  expect_error("recovery: {alpha_slow: 0.2, alpha_fast: 0.1}\n", "recovery", 1);
  expect_error("kld: [1, 2]\n", "kld", 1);
  expect_error("laser_likelihood_exponent: 0\n", "laser_likelihood_exponent", 1);
}

TEST(MclConfig, ValidateNamesTheField) {
  MclConfig c;
  c.max_particles = 10;
  try {
    validate(c);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "max_particles");
    // A config built in code is not lowered: the message says how to go below 2000.
    EXPECT_NE(e.expected().find("set both"), std::string::npos) << e.what();
  }
}

// One validator: a config built in code gets the same checks as one read
// from YAML, the rules the loader alone once had included.
TEST(MclConfig, CodeAndYamlGetTheSameChecks) {
  const auto rejected_in_code = [](auto change) {
    MclConfig c;
    change(c);
    try {
      validate(c);
    } catch (const ConfigError& e) {
      return e.key();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(rejected_in_code([](MclConfig& c) { c.threads = 65; }), "threads");
  EXPECT_EQ(rejected_in_code([](MclConfig& c) { c.recovery.alpha_fast = 0.0005; }), "recovery.alpha_fast");
  EXPECT_EQ(rejected_in_code([](MclConfig& c) { c.recovery.random_fraction = 0.6; }), "recovery.random_fraction");
  EXPECT_EQ(rejected_in_code([](MclConfig& c) { c.recovery.occlusion_margin = -0.1; }), "recovery.occlusion_margin");
  EXPECT_EQ(rejected_in_code([](MclConfig& c) { c.likelihood_field.hit_weight = 1.5; }), "likelihood_field.hit_weight");
  EXPECT_EQ(rejected_in_code([](MclConfig& c) { c.recovery.random_fraction = 0.5; }), "accepted");
  EXPECT_EQ(rejected_in_code([](MclConfig& c) { c.odometry_check.accept_drop = 0.1; }), "odometry_check.accept_drop");
  EXPECT_EQ(rejected_in_code([](MclConfig& c) { c.odometry_check.margin_theta = 4.0; }), "odometry_check.margin_theta");
  expect_error("odometry_check:\n  trigger_drop: 0\n", "odometry_check.trigger_drop", 2);
  expect_error("odometry_check: {enabled: true, trigger: 1}\n", "odometry_check.trigger", 1);
  expect_error("threads: 65\n", "threads", 1);
  expect_error("recovery:\n  alpha_fast: 0.0005\n", "recovery.alpha_fast", 2);
  expect_error("recovery:\n  random_fraction: 0.6\n", "recovery.random_fraction", 2);
  expect_error("likelihood_field:\n  hit_weight: 1.5\n", "likelihood_field.hit_weight", 2);
  EXPECT_EQ(parse("recovery: {random_fraction: 0.5}\n").recovery.random_fraction, 0.5);
}

TEST(MclConfigYaml, AGivenMinimumAboveTheMaximumSaysHowToChoose) {
  try {
    parse("min_particles: 3000\nmax_particles: 1000\n");
    FAIL() << "no error";
  } catch (const world::InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(e.expected().find("min_particles (3000)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace localization
