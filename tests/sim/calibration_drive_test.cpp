#include "sim/calibration_drive.h"
#include "sim/stream_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>
#include <variant>

#include "cameras/scene.h"
#include "sim/path_planner.h"
#include "sim/simulator.h"
#include "world/generators.h"

namespace {

// The office of scenarios/office_cameras.yaml (the office generator's
// defaults) with its two wall cameras.
struct Office {
  world::WorldGeometry world = world::make_office();
  world::OccupancyGrid map = world::rasterize(world);
  sim::RobotConfig robot;
  double clearance = sim::planning_clearance(robot);
  world::DistanceField field{map, clearance + map.resolution()};
  std::vector<cameras::CameraConfig> cameras;
  std::map<std::string, cameras::FloorRegion> views;  // on the marker plane
  std::vector<sim::CameraRoute> routes;

  Office() {
    const double marker_height = cameras::RobotAppearance{}.marker_height();  // 0.405 m
    for (const auto& [id, x, k1] : {std::tuple{"west", 4.0, -0.05}, std::tuple{"east", 14.5, 0.0}}) {
      cameras::CameraConfig c;
      c.id = id;
      c.intrinsics = cameras::CameraIntrinsics::from_hfov(480, 360, M_PI / 2);
      c.intrinsics.k1 = k1;
      c.pose = cameras::CameraPose::look_at({x, 4.3, 2.4}, {x, 5.8, 0.0});
      cameras::VisibleFloorParams plane;
      plane.plane_height = marker_height;
      views[id] = cameras::visible_floor_region(c.camera(), world, plane);
      sim::CoverageParams coverage;
      coverage.clearance = clearance;
      coverage.min_sweep_length = 50.0;  // 200 pairs 0.2 m apart, plus what the turns lose
      routes.push_back(sim::camera_route(c, world, marker_height, map, field, coverage));
      cameras.push_back(c);
    }
  }
};

const Office& office() {
  static const Office o;
  return o;
}

double distance_to_walls(const world::WorldGeometry& w, const Eigen::Vector2d& p) {
  double d = INFINITY;
  for (const auto& f : w.footprints())
    for (std::size_t i = 0; i < f.vertices.size(); ++i) {
      const Eigen::Vector2d a = f.vertices[i], ab = f.vertices[(i + 1) % f.vertices.size()] - a;
      const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      d = std::min(d, (p - a - t * ab).norm());
    }
  return d;
}

struct DriveLog {
  std::map<std::string, double> metres_in_view;      // true path inside each camera's marker-plane view
  std::map<std::string, int> pairs;                  // kept 0.2 m apart while that camera's leg runs
  std::vector<std::pair<double, std::string>> legs;  // (time s, camera) whenever the leg changes
  double done_at = -1.0;                             // s, when the drive was done
  double min_wall_distance = INFINITY;               // m, robot centre to the nearest wall or furniture
  double least_progress_30s = INFINITY;              // m driven in the slowest 30 s window before done
  std::vector<sim::SkippedCamera> skipped;
};

// Drives the whole calibration; with `collect_pairs` a stand-in for the pair
// collector (the camera "sees" the robot when its centre is in the view, at
// 10 Hz) calls finish_camera at 200 pairs.
DriveLog drive(bool collect_pairs) {
  const Office& o = office();
  sim::SimulatorConfig config;
  config.world = o.world;
  config.robots[0].robot = o.robot;
  config.robots[0].robot.start = {1.5, 5.4, 0.0};
  config.robots[0].laser.enabled = false;
  config.robots[0].odometry.model = sim::OdometryNoiseConfig::Model::kNone;
  config.duration_s = 1500.0;
  sim::Simulator simulator(config);
  sim::ControllerConfig driving;
  driving.speed = 0.3;
  auto owned = std::make_unique<sim::CalibrationDrive>(o.map, config.robots[0].robot, driving, o.routes, o.clearance);
  sim::CalibrationDrive* calibration = owned.get();
  simulator.set_controller(std::move(owned));

  DriveLog log;
  Eigen::Vector2d last = config.robots[0].robot.start.translation(), last_pair(NAN, NAN);
  double driven = 0.0, window_start_s = 0.0, window_start_m = 0.0;
  std::optional<std::string> leg;
  sim::for_each_measurement(simulator, [&](const world::Measurement& m) {
    const auto* truth = std::get_if<world::GroundTruth>(&m);
    if (truth == nullptr) return;
    const Eigen::Vector2d p = truth->pose.translation();
    for (const auto& [id, view] : o.views)
      if (view.contains(p) && view.contains(last)) log.metres_in_view[id] += (p - last).norm();
    driven += (p - last).norm();
    last = p;
    log.min_wall_distance = std::min(log.min_wall_distance, distance_to_walls(o.world, p));
    if (calibration->current_camera() != leg) {
      leg = calibration->current_camera();
      log.legs.emplace_back(truth->stamp, leg.value_or("done"));
    }
    if (calibration->done()) {
      if (log.done_at < 0.0) log.done_at = truth->stamp;
      return;
    }
    if (truth->stamp - window_start_s >= 30.0) {
      log.least_progress_30s = std::min(log.least_progress_30s, driven - window_start_m);
      window_start_s = truth->stamp, window_start_m = driven;
    }
    const bool frame = std::lround(truth->stamp * 100.0) % 10 == 0;  // 10 Hz
    if (collect_pairs && frame && o.views.at(*leg).contains(p) && !((p - last_pair).norm() < 0.2)) {
      last_pair = p;
      if (++log.pairs[*leg] == 200) {
        calibration->finish_camera(*leg);
        last_pair = Eigen::Vector2d(NAN, NAN);
      }
    }
  });
  log.skipped = calibration->skipped();
  return log;
}

const DriveLog& full_drive() {
  static const DriveLog log = drive(false);
  return log;
}

TEST(CalibrationDrive, OfficeSweepsBothCamerasWithoutTouchingWalls) {
  const Office& o = office();
  ASSERT_EQ(o.routes.size(), 2u);
  for (const auto& r : o.routes) ASSERT_FALSE(r.waypoints.empty()) << r.camera_id;
  const DriveLog& log = full_drive();
  std::printf(
      "full drive: done at %.1f s; in view west %.1f m, east %.1f m; closest to a wall %.3f m; "
      "slowest 30 s: %.2f m\n",
      log.done_at, log.metres_in_view.at("west"), log.metres_in_view.at("east"), log.min_wall_distance,
      log.least_progress_30s);
  EXPECT_TRUE(log.skipped.empty());
  ASSERT_GT(log.done_at, 0.0) << "not done in 1500 s";
  EXPECT_LT(log.done_at, 900.0);
  // Room for 200 pairs 0.2 m apart in each view.
  EXPECT_GE(log.metres_in_view.at("west"), 40.0);
  EXPECT_GE(log.metres_in_view.at("east"), 40.0);
  // Footprint 0.25 m: never against a wall, and never stalled.
  EXPECT_GT(log.min_wall_distance, o.robot.description.footprint_radius + 0.02);
  EXPECT_GT(log.least_progress_30s, 1.0);
  ASSERT_EQ(log.legs.size(), 3u);
  EXPECT_EQ(log.legs[0].second, "west");
  EXPECT_EQ(log.legs[1].second, "east");
  EXPECT_EQ(log.legs[2].second, "done");
}

TEST(CalibrationDrive, FinishCameraCutsTheLegShort) {
  const DriveLog& full = full_drive();
  const DriveLog cut = drive(true);
  ASSERT_EQ(full.legs.size(), 3u);
  ASSERT_EQ(cut.legs.size(), 3u);
  std::printf(
      "with 200 pairs per camera: west done at %.1f s (full sweep %.1f s), drive done at %.1f s "
      "(full %.1f s)\n",
      cut.legs[1].first, full.legs[1].first, cut.done_at, full.done_at);
  EXPECT_EQ(cut.pairs.at("west"), 200);
  EXPECT_EQ(cut.pairs.at("east"), 200);
  EXPECT_LT(cut.legs[1].first, full.legs[1].first - 10.0);
  EXPECT_LT(cut.done_at, full.done_at - 20.0);
  EXPECT_EQ(cut.legs[1].second, "east");
}

TEST(CalibrationDrive, UnreachableLegIsSkippedWithAReason) {
  const Office& o = office();
  // A route that starts inside a wall (the corridor's south wall at y 4.2).
  std::vector<sim::CameraRoute> routes{{"walled", {{4.0, 4.2}, {5.0, 4.2}}}, o.routes[1], {"empty", {}}};
  sim::ControllerConfig driving;
  sim::CalibrationDrive calibration(o.map, o.robot, driving, routes, o.clearance);
  EXPECT_EQ(calibration.current_camera(), "walled");
  calibration.command(0.0, {1.5, 5.4, 0.0});
  EXPECT_EQ(calibration.current_camera(), "east");
  ASSERT_EQ(calibration.skipped().size(), 1u);
  EXPECT_EQ(calibration.skipped()[0].camera_id, "walled");
  EXPECT_NE(calibration.skipped()[0].reason.find("no collision-free path"), std::string::npos);
  calibration.finish_camera("east");
  EXPECT_EQ(calibration.current_camera(), "empty");
  // It comes to rest (0.3 s) before the next leg; that one has no route.
  EXPECT_EQ(calibration.command(1.0, {1.5, 5.4, 0.0}).left, 0.0);
  EXPECT_FALSE(calibration.done());
  EXPECT_EQ(calibration.command(2.0, {1.5, 5.4, 0.0}).left, 0.0);
  EXPECT_TRUE(calibration.done());
  ASSERT_EQ(calibration.skipped().size(), 2u);
  EXPECT_EQ(calibration.skipped()[1].camera_id, "empty");
}

}  // namespace
