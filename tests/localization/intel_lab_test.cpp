// This library alone on real scans: the Intel Research Lab CARMEN log (180
// beams, sparse scans, poor odometry; ../shared/data/real/intel_lab). Not
// the product's figure on that log (tests/tools/real_logs_test.cpp runs the
// real player and `dsmcl map`'s map): a test-only reader of FLASER and ODOM
// lines (localization/ links no log player), a map of scan end points only,
// range_max 40 m where the player uses 80. The filter starts at the first
// corrected (SLAM) pose, tracks with the raw odometry, and its estimate is
// compared with the corrected poses.
#include <gtest/gtest.h>

#include "shared_data.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "localization/mcl.h"

namespace localization {
namespace {

struct IntelScan {
  std::vector<float> ranges;
  world::Pose2 corrected;
  world::Pose2 odometry_before;  // the ODOM line just before: previous corrected pose + raw motion
};

std::vector<IntelScan> read_intel_log(const std::string& path) {
  std::ifstream in(path);
  std::vector<IntelScan> scans;
  world::Pose2 odometry;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string tag;
    fields >> tag;
    double x, y, theta;
    if (tag == "ODOM" && fields >> x >> y >> theta) odometry = world::Pose2(x, y, theta);
    if (tag != "FLASER") continue;
    int n = 0;
    fields >> n;
    IntelScan s;
    s.ranges.resize(n);
    for (float& r : s.ranges) fields >> r;
    fields >> x >> y >> theta;
    s.corrected = world::Pose2(x, y, theta);
    s.odometry_before = odometry;
    scans.push_back(s);
  }
  return scans;
}

// CARMEN's 180-beam convention: beam i at -90 + i degrees.
world::LaserScan laser(const IntelScan& s) {
  world::LaserScan l;
  l.ranges = s.ranges;
  l.angle_min = -M_PI / 2;
  l.angle_increment = M_PI / 180;
  l.range_min = 0.0;
  l.range_max = 40.0;  // the SICK's longest useful returns here; farther readings count as no return
  return l;
}

std::shared_ptr<const world::OccupancyGrid> map_from_corrected_poses(const std::vector<IntelScan>& scans) {
  std::vector<Eigen::Vector2d> ends;
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const IntelScan& s : scans) {
    const world::LaserScan l = laser(s);
    for (std::size_t i = 0; i < l.ranges.size(); ++i) {
      if (!(l.ranges[i] < l.range_max)) continue;
      const double a = s.corrected.theta + l.beam_angle(i);
      ends.push_back(s.corrected.translation() + l.ranges[i] * Eigen::Vector2d(std::cos(a), std::sin(a)));
      lo = lo.cwiseMin(ends.back());
      hi = hi.cwiseMax(ends.back());
    }
  }
  const double res = 0.05;
  auto g = std::make_shared<world::OccupancyGrid>(static_cast<int>((hi.x() - lo.x()) / res) + 20,
                                                  static_cast<int>((hi.y() - lo.y()) / res) + 20, res,
                                                  lo - Eigen::Vector2d(0.5, 0.5));
  for (const Eigen::Vector2d& e : ends) {
    const world::CellIndex c = g->cell_of(e);
    if (g->in_bounds(c.col, c.row)) g->set(c.col, c.row, world::OccupancyGrid::kOccupied);
  }
  return g;
}

TEST(IntelLab, DefaultsTrackTheScansOnAnEndPointMap) {
  const std::string path = std::string(DSMCL_SHARED_DIR) + "/data/real/intel_lab/intel-corrected.log";
  DSMCL_REQUIRE_SHARED_FILE(path);
  const std::vector<IntelScan> scans = read_intel_log(path);
  ASSERT_EQ(scans.size(), 910u);
  Mcl mcl(MclConfig{}, map_from_corrected_poses(scans), 1);
  mcl.initialize_gaussian(scans[0].corrected, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  // Raw odometry, chained: the motion from each corrected pose to the next
  // scan's ODOM line.
  world::Pose2 odometry(0, 0, 0);
  double sum_position = 0.0, sum_heading = 0.0;
  int far_off = 0;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    if (k > 0) odometry = odometry.compose(scans[k - 1].corrected.between(scans[k].odometry_before));
    mcl.on_odometry({0.0, odometry});
    mcl.on_laser(laser(scans[k]));
    const world::Pose2 e = mcl.estimate().pose;
    const double position = (e.translation() - scans[k].corrected.translation()).norm();
    sum_position += position * position;
    sum_heading += std::pow(world::angle_difference(e.theta, scans[k].corrected.theta), 2);
    if (position > 0.5) ++far_off;
  }
  // Measured: 0.072 m, 0.90 deg, none off by more than 0.5 m.
  EXPECT_LE(std::sqrt(sum_position / scans.size()), 0.12);
  EXPECT_LE(std::sqrt(sum_heading / scans.size()), 2.0 * M_PI / 180.0);
  EXPECT_EQ(far_off, 0);
}

}  // namespace
}  // namespace localization
