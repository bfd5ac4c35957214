// Golden hashes of the filter: every particle, weight, estimate and counter
// after each step of a few short office runs that reach every part of Mcl
// (both laser models and fields, tempering, the odometry check, the
// occlusion rule, KLD, augmented MCL, selective resampling, every camera
// update, detection resetting, the hooks). Recorded with the filter of
// fa62df6 (before it was split into parts); a change of any bit of any
// figure changes the hash. As Box2D keeps for its determinism.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "localization/mcl.h"
#include "localization/sensor/detection_model.h"
#include "world/visibility_raster.h"
#include "office_driver.h"

namespace localization {
namespace {

using localization_test::office_grid;

class Hash {
 public:
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) h_ = (h_ ^ p[i]) * 0x100000001B3ULL;
  }
  void add(double v) { add(&v, sizeof v); }
  void add(std::size_t v) { add(&v, sizeof v); }
  void add(const std::vector<double>& v) {
    add(v.size());
    if (!v.empty()) add(v.data(), v.size() * sizeof(double));
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ULL;
};

void add_filter(Hash& h, const Mcl& mcl) {
  const ParticleSet& p = mcl.particles();
  h.add(p.x);
  h.add(p.y);
  h.add(p.theta);
  h.add(p.log_weight);
  const Estimate e = mcl.estimate();
  h.add(e.pose.x);
  h.add(e.pose.y);
  h.add(e.pose.theta);
  h.add(e.covariance.data(), sizeof(double) * 9);
  h.add(e.clusters.size());
  for (const Cluster& c : e.clusters) {
    h.add(c.mean.x);
    h.add(c.mean.y);
    h.add(c.mean.theta);
    h.add(c.weight);
    h.add(c.covariance.data(), sizeof(double) * 9);
  }
  h.add(mcl.effective_sample_size());
  h.add(mcl.mean_sample_distance(Eigen::Vector2d(7.0, 2.0)));
  h.add(mcl.random_sample_probability());
  h.add(mcl.last_tempering());
  for (std::size_t v : {mcl.size(), mcl.update_count(), mcl.collapse_count(), mcl.last_beam_count(),
                        mcl.odometry_rejection_count(), mcl.odometry_check_count(), mcl.last_occluded_beam_count(),
                        mcl.occluded_update_count(), mcl.tracking_field_update_count(), mcl.detection_count(),
                        mcl.negative_detection_count(), mcl.detection_reset_count()})
    h.add(v);
  h.add(static_cast<std::size_t>(mcl.last_update_used_tracking_field()));
}

struct GoldenRun {
  MclConfig config;
  bool global = false;
  int scans = 120;
  bool cameras = false;
  double flip_from = 0.0, flip_to = 0.0;  // odometry increments reversed (s)
  double kidnap_time = -1.0;
  int collapse_at = -1;  // scan before which a hook explains nothing
};

std::uint64_t run(const GoldenRun& g) {
  const auto grid = office_grid();
  localization_test::OfficeDriver driver(grid, localization_test::office_loop(), 0, {}, 5);
  Mcl mcl(g.config, grid, 11);
  if (g.global)
    mcl.initialize_global();
  else
    mcl.initialize_gaussian(driver.truth(), Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  const DetectionModel detections({}, *grid);
  world::VisibilityRasterParams vp;
  vp.detection_rate = 0.995;
  const world::VisibilityRaster west("west", {{{1.0, 1.0}, {9.0, 1.0}, {9.0, 9.0}, {1.0, 9.0}}}, {}, *grid, vp);
  const world::VisibilityRaster east("east", {{{8.0, 0.5}, {16.0, 0.5}, {16.0, 6.0}, {8.0, 6.0}}}, {}, *grid, vp);
  Hash h;
  mcl.on_odometry(driver.odometry());
  world::Pose2 previous = driver.odometry().pose, reported = previous;
  bool kidnapped = false;
  for (int k = 0; k < g.scans; ++k) {
    driver.step();
    if (g.kidnap_time >= 0.0 && !kidnapped && driver.time() >= g.kidnap_time) {
      driver.kidnap(3);
      kidnapped = true;
    }
    const world::OdometryReading odometry = driver.odometry();
    world::Pose2 d = previous.between(odometry.pose);
    previous = odometry.pose;
    if (g.flip_from <= odometry.stamp && odometry.stamp < g.flip_to) d = world::Pose2(-d.x, -d.y, -d.theta);
    reported = reported.compose(d);
    mcl.on_odometry({odometry.stamp, reported});
    if (g.cameras && k % 3 == 1) {
      // Captured 0.1 s ago, near the truth then (or 4 m off, now and then).
      const double stamp = odometry.stamp - 0.1;
      const std::optional<world::Pose2> then = mcl.odometry_at(stamp);
      h.add(static_cast<std::size_t>(then.has_value()));
      DetectionObservation o;
      o.stamp = stamp;
      o.camera_id = "west";
      o.position = driver.truth().translation() + (k % 15 == 4 ? Eigen::Vector2d(4.0, 0.0) : Eigen::Vector2d(0.05, -0.03));
      o.covariance = Eigen::Matrix2d::Identity() * 0.01;
      if (k % 2)
        h.add(static_cast<std::size_t>(mcl.apply_detection(detections, o, DetectionResetting{})));
      else
        h.add(static_cast<std::size_t>(mcl.apply_detection(detections, o)));
    }
    if (g.cameras && k % 4 == 2) h.add(static_cast<std::size_t>(mcl.apply_negative_detection(west, odometry.stamp - 0.05)));
    if (g.cameras && k % 4 == 3)
      h.add(static_cast<std::size_t>(mcl.apply_negative_detections({&west, &east}, odometry.stamp - 0.2)));
    if (g.cameras && k % 10 == 5) {
      const Eigen::Vector2d t = driver.truth().translation();
      mcl.apply_log_likelihood([&](const world::Pose2& p) { return -0.5 * (p.translation() - t).squaredNorm(); });
      h.add(static_cast<std::size_t>(mcl.apply_log_likelihood_at(
          odometry.stamp - 0.3, [&](const world::Pose2& p) { return -0.25 * (p.translation() - t).norm(); })));
      h.add(static_cast<std::size_t>(mcl.apply_log_likelihood_at(odometry.stamp - 60.0, [](const world::Pose2&) { return 0.0; })));
    }
    if (k == g.collapse_at) mcl.apply_log_likelihood([](const world::Pose2&) { return -INFINITY; });  // a collapse
    h.add(static_cast<std::size_t>(mcl.on_laser(driver.scan())));
    add_filter(h, mcl);
  }
  return h.value();
}

MclConfig base(std::size_t max_particles) {
  MclConfig c = localization_test::small_config();
  c.max_particles = max_particles;
  c.min_particles = std::min<std::size_t>(200, max_particles);
  return c;
}

// Prints the hashes when they differ, so that a deliberate change can record new ones.
void expect_hash(const char* name, const GoldenRun& g, std::uint64_t expected) {
  const std::uint64_t actual = run(g);
  EXPECT_EQ(actual, expected) << name << ": 0x" << std::hex << actual;
}

TEST(FilterGolden, TrackingWithCamerasFlipsAndAKidnapping) {
  GoldenRun g;
  g.config = base(2000);
  g.cameras = true;
  g.flip_from = 3.0;
  g.flip_to = 4.0;
  g.kidnap_time = 8.0;
  g.scans = 160;
  expect_hash("tracking", g, 0x6f52e3cbd89dbc36ULL);
}

TEST(FilterGolden, GlobalLikelihoodFieldWithoutTrackingField) {
  GoldenRun g;
  g.config = base(3000);
  g.config.likelihood_field.tracking_hit_stddev = 0.0;
  g.config.recovery.random_fraction = 0.02;
  g.config.laser_likelihood_exponent = 0.5;
  g.config.threads = 2;
  g.global = true;
  g.cameras = true;
  g.collapse_at = 40;
  expect_hash("global", g, 0xbd255bb3f221cd8eULL);
}

TEST(FilterGolden, FixedCountSelectiveNoCheck) {
  GoldenRun g;
  g.config = base(1000);
  g.config.kld.enabled = false;
  g.config.min_particles = 1000;
  g.config.selective_resampling = true;
  g.config.odometry_check.enabled = false;
  g.config.recovery.occlusion_margin = 0.0;
  g.config.tempering_min_ess_fraction = 0.0;
  g.config.update_min_d = 0.05;
  g.cameras = true;
  g.kidnap_time = 5.0;
  g.collapse_at = 40;
  expect_hash("fixed", g, 0x784f3c4fe8e63c8eULL);
}

TEST(FilterGolden, BeamModelGlobal) {
  GoldenRun g;
  g.config = base(1500);
  g.config.laser_model = "beam";
  g.config.beam.table_angles = 72;
  g.global = true;
  g.scans = 60;
  g.cameras = true;
  g.flip_from = 2.0;
  g.flip_to = 2.5;
  g.collapse_at = 40;
  expect_hash("beam", g, 0xb5d7c5cfc5c70266ULL);
}

}  // namespace
}  // namespace localization
