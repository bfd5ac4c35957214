#include "sim/example_scenes.h"

#include "world/generators.h"

namespace sim {

SimulatorConfig office_patrol_config(std::uint64_t seed, double duration_s) {
  SimulatorConfig c;
  c.world = world::make_office();
  c.seed = seed;
  c.duration_s = duration_s;
  // The corridor's free space is y in [4.25, 6.15]; the bench fills [4.3, 4.7] for x in [3.0, 4.2].
  c.robots[0].robot.start = world::Pose2(1.0, 5.2, 0.0);
  c.robots[0].controller.type = ControllerConfig::Type::kWaypoints;
  c.robots[0].controller.speed = 0.4;
  c.robots[0].controller.waypoints = {{8.0, 5.2}, {18.5, 5.3}, {10.0, 5.1}, {1.0, 5.2}};
  c.robots[0].controller.loop = true;
  ObstacleConfig person;
  person.name = "person";
  person.radius = 0.2;
  person.waypoints = {{16.0, 5.85}, {9.0, 5.85}};
  person.speed = 0.6;
  ObstacleConfig trolley;
  trolley.name = "trolley";
  trolley.shape = ObstacleConfig::Shape::kBox;
  trolley.size = {0.5, 0.3};
  trolley.height = 1.0;
  trolley.waypoints = {{6.0, 4.55}, {13.0, 4.55}};
  trolley.speed = 0.3;
  c.obstacles = {person, trolley};
  return c;
}

}  // namespace sim
