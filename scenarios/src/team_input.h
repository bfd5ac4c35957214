#pragma once
// What the team's robot-mounted cameras saw of each other, to the team's
// localizers (private to the runner). A sighting of robot j by robot i's
// camera weighs, for each localizer name that uses robot detections,
// robot j's localizer by robot i's belief through the sighting and robot
// i's by robot j's (eq. 8 both ways; localization/sensor/team_density.h),
// each only where the other's belief is confident enough to tell it
// something (a globally lost robot's mixture says little and costs most).
// A pair's sightings are used again only after each robot has moved or
// turned enough since (TeamExchangeGate: information is not counted twice).

#include <map>
#include <string>
#include <vector>

#include "cameras/camera_pipeline.h"
#include "localization/policies/team_exchange.h"
#include "localizer_run.h"
#include "scenarios/recorder.h"
#include "scenarios/scenario.h"
#include "world/measurements.h"

namespace scenarios {

class TeamInput {
 public:
  // Records each mounted camera's learned relative model in events.csv
  // (`relative_model`, at the run's start); `cameras` may be null.
  TeamInput(const Scenario& scenario, std::vector<LocalizerRun>& localizers, RunRecorder& recorder,
            const cameras::CameraPipeline* cameras);

  // Each robot's odometry, for the gates' travel.
  void on_odometry(const world::OdometryReading& odometry);
  // A mounted camera's sighting: events.csv, then the localizers.
  void on_sighting(const cameras::RobotSighting& sighting, double stamp);
  // Recent sightings (the last 2 s before `stamp`), for the snapshots' lines.
  std::vector<cameras::RobotSighting> recent(double stamp) const;

 private:
  LocalizerRun* run(std::size_t robot, const std::string& localizer);

  const Scenario& sc_;
  std::vector<LocalizerRun>& locs_;
  RunRecorder& rec_;
  double outlier_density_;  // 1 / free area (1/m^2)
  std::map<std::string, localization::TeamExchangeGate> gates_;  // by localizer name
  std::vector<cameras::RobotSighting> recent_;
};

}  // namespace scenarios
