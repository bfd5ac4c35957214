// `dsmcl map`: scans at reference poses -> occupancy grid -> map_server files.

#include "map_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "sim/logs/carmen_log.h"
#include "world/input_error.h"
#include "world/map_server.h"
#include "world/mapping.h"

namespace tools {
namespace {

// Reference poses further apart than this are not interpolated between
// (seconds; TRUEPOS lines come at odometry rate, about 10-20 Hz).
constexpr double kMaxReferenceGap = 1.0;

// The reference pose of a scan from the reference poses just before and
// just after it in the stream: one with the scan's own stamp (the corrected
// layout writes it right before the scan), else linear between the two.
// Stream order, not stamps alone, because clamped stamps can repeat.
std::optional<world::Pose2> reference_between(const world::GroundTruth* before, const world::GroundTruth* after,
                                              double stamp) {
  if (before && before->stamp == stamp) return before->pose;
  if (after && after->stamp == stamp) return after->pose;
  if (!before || !after || after->stamp - before->stamp > kMaxReferenceGap || after->stamp <= before->stamp)
    return std::nullopt;
  const world::Pose2& a = before->pose;
  const world::Pose2& b = after->pose;
  const double f = (stamp - before->stamp) / (after->stamp - before->stamp);
  return world::Pose2(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.theta + f * world::angle_difference(b.theta, a.theta));
}

}  // namespace

int run_map_command(const MapCommandOptions& o) {
  if (o.log.empty()) throw world::InputError("dsmcl map", 0, "--log", "expected a log file");
  if (o.out_yaml.empty()) throw world::InputError("dsmcl map", 0, "--out", "expected the map YAML to write");
  if (!(o.resolution > 0.0)) throw world::InputError("dsmcl map", 0, "--resolution", "expected a number > 0");
  if (std::filesystem::path(o.log).extension() == ".bag")
    throw world::InputError(o.log, 0, "--log",
                            "a log with reference poses (a corrected CARMEN log or one with TRUEPOS lines); "
                            "a ROS bag has none");

  const sim::CarmenLogPlayer log(o.log);
  const std::vector<world::Measurement>& stream = log.measurements();
  // For each position in the stream, the next reference pose at or after it.
  std::vector<const world::GroundTruth*> next_truth(stream.size() + 1, nullptr);
  for (std::size_t i = stream.size(); i-- > 0;)
    next_truth[i] = std::holds_alternative<world::GroundTruth>(stream[i]) ? &std::get<world::GroundTruth>(stream[i])
                                                                          : next_truth[i + 1];
  std::vector<world::PosedScan> posed;
  std::size_t scans = 0, references = 0;
  const world::GroundTruth* previous_truth = nullptr;
  for (std::size_t i = 0; i < stream.size(); ++i) {
    if (const auto* g = std::get_if<world::GroundTruth>(&stream[i])) {
      previous_truth = g;
      ++references;
    } else if (const auto* s = std::get_if<world::LaserScan>(&stream[i])) {
      ++scans;
      if (auto pose = reference_between(previous_truth, next_truth[i + 1], s->stamp)) posed.push_back({*pose, *s});
    }
  }
  if (posed.empty())
    throw world::InputError(o.log, 0, "--log",
                            "scans with reference poses (FLASER in a corrected log, or TRUEPOS lines), found " +
                                std::to_string(scans) + " scans and " + std::to_string(references) +
                                " reference poses that do not pair");

  world::MappingOptions options;
  options.resolution = o.resolution;
  // No-return beams clear nothing here: on the Intel log (SICK, 81.83 m =
  // no return) clearing them 30 m drew a 83 m x 80 m starburst of free space
  // around a 40 m x 38 m building and cut streaks through its rooms.
  options.no_return_range = 0.0;
  const world::OccupancyGrid grid = world::build_occupancy_map(posed, options);
  world::save_map_server(grid, o.out_yaml);
  std::cout << "map: " << grid.width() << " x " << grid.height() << " cells at " << grid.resolution() << " m from "
            << posed.size() << " scans (" << scans - posed.size() << " without a reference pose skipped); "
            << grid.count(world::OccupancyGrid::kOccupied) << " occupied, " << grid.count(world::OccupancyGrid::kFree)
            << " free; wrote " << o.out_yaml << "\n";
  return 0;
}

Command map_command() {
  auto o = std::make_shared<MapCommandOptions>();
  Command c("map", "Build an occupancy map (map_server YAML + PGM) from a log with reference poses",
            [o] { return run_map_command(*o); });
  c.option("--log", o->log, "CARMEN log with reference poses").required();
  c.option("--out", o->out_yaml, "Map YAML to write (the PGM goes beside it)").required();
  c.option("--resolution", o->resolution, "Metres per cell").show_default();
  return c;
}

}  // namespace tools
