#include "filter_runs.h"

#include <cmath>

namespace localization_test {

RunRecord run_office(const localization::MclConfig& config, std::uint64_t seed, const RunOptions& o) {
  const auto grid = office_grid();
  OfficeDriver driver(grid, office_loop(), o.start_waypoint, o.driver, seed);
  localization::Mcl mcl(config, grid, seed + 1000);
  if (o.global)
    mcl.initialize_global();
  else
    mcl.initialize_gaussian(driver.truth(), Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  RunRecord r;
  mcl.on_odometry(driver.odometry());
  world::Pose2 previous = driver.odometry().pose, reported = previous;
  bool kidnapped = false;
  while (driver.time() < o.duration) {
    driver.step();
    if (o.kidnap_time && !kidnapped && driver.time() >= *o.kidnap_time) {
      driver.kidnap(o.kidnap_waypoint);
      kidnapped = true;
    }
    const world::OdometryReading odometry = driver.odometry();
    world::Pose2 d = previous.between(odometry.pose);
    previous = odometry.pose;
    if (o.flip_from <= odometry.stamp && odometry.stamp < o.flip_to) d = world::Pose2(-d.x, -d.y, -d.theta);
    reported = reported.compose(d);
    mcl.on_odometry({odometry.stamp, reported});
    mcl.on_laser(driver.scan());
    const localization::Estimate e = mcl.estimate();
    r.time.push_back(driver.time());
    r.position_error.push_back((e.pose.translation() - driver.truth().translation()).norm());
    r.heading_error.push_back(std::abs(world::angle_difference(e.pose.theta, driver.truth().theta)));
    r.particles.push_back(mcl.size());
  }
  r.odometry_rejections = mcl.odometry_rejection_count();
  return r;
}

std::optional<double> converged_since(const RunRecord& r, double threshold, double from) {
  std::optional<double> since;
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    if (r.time[i] < from) continue;
    if (r.position_error[i] >= threshold)
      since.reset();
    else if (!since)
      since = r.time[i];
  }
  return since;
}

}  // namespace localization_test
