#include "sim/logs/log_map.h"

#include <filesystem>
#include <optional>

#include "sim/logs/carmen_log.h"
#include "sim/logs/ros2_bag_player.h"
#include "world/input_error.h"

namespace sim {
namespace {

// Reference poses further apart than this are not interpolated between
// (seconds; TRUEPOS lines come at odometry rate, about 10-20 Hz).
constexpr double kMaxReferenceGap = 1.0;

std::optional<world::Pose2> reference_between(const world::GroundTruth* before, const world::GroundTruth* after,
                                              double stamp, double max_gap_s) {
  if (before && before->stamp == stamp) return before->pose;
  if (after && after->stamp == stamp) return after->pose;
  if (!before || !after || after->stamp - before->stamp > max_gap_s || after->stamp <= before->stamp)
    return std::nullopt;
  const world::Pose2& a = before->pose;
  const world::Pose2& b = after->pose;
  const double f = (stamp - before->stamp) / (after->stamp - before->stamp);
  return world::Pose2(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.theta + f * world::angle_difference(b.theta, a.theta));
}

}  // namespace

std::vector<world::PosedScan> scans_at_reference_poses(const std::vector<world::Measurement>& stream,
                                                       double max_gap_s) {
  // For each position in the stream, the next reference pose at or after it.
  std::vector<const world::GroundTruth*> next_truth(stream.size() + 1, nullptr);
  for (std::size_t i = stream.size(); i-- > 0;)
    next_truth[i] = std::holds_alternative<world::GroundTruth>(stream[i]) ? &std::get<world::GroundTruth>(stream[i])
                                                                          : next_truth[i + 1];
  std::vector<world::PosedScan> posed;
  const world::GroundTruth* previous_truth = nullptr;
  for (std::size_t i = 0; i < stream.size(); ++i) {
    if (const auto* g = std::get_if<world::GroundTruth>(&stream[i])) {
      previous_truth = g;
    } else if (const auto* s = std::get_if<world::LaserScan>(&stream[i])) {
      if (auto pose = reference_between(previous_truth, next_truth[i + 1], s->stamp, max_gap_s))
        posed.push_back({*pose, *s});
    }
  }
  return posed;
}

LogMap map_from_log(const std::string& log, double resolution) {
  if (!(resolution > 0.0)) throw world::InputError(log, 0, "--resolution", "expected a number > 0");
  if (std::filesystem::path(log).extension() == ".bag")
    throw world::InputError(log, 0, "--log",
                            "a log with reference poses (a corrected CARMEN log or one with TRUEPOS lines); "
                            "a ROS bag has none");
  // A ROS 2 bag's reference poses: its one PoseStamped (or
  // PoseWithCovarianceStamped) topic.
  const bool ros2 = Ros2Bag::is_ros2_bag(log);
  std::vector<world::Measurement> stream =
      ros2 ? Ros2BagPlayer(log).measurements() : CarmenLogPlayer(log).measurements();
  LogMap out;
  for (const auto& m : stream) {
    out.scans += std::holds_alternative<world::LaserScan>(m);
    out.references += std::holds_alternative<world::GroundTruth>(m);
  }
  const std::vector<world::PosedScan> posed = scans_at_reference_poses(stream, kMaxReferenceGap);
  if (posed.empty())
    throw world::InputError(log, 0, "--log",
                            std::string(ros2 ? "scans with reference poses (a geometry_msgs/msg/PoseStamped topic), found "
                                             : "scans with reference poses (FLASER in a corrected log, or TRUEPOS lines), found ") +
                                std::to_string(out.scans) + " scans and " + std::to_string(out.references) +
                                " reference poses that do not pair");
  out.posed = posed.size();
  world::MappingOptions options;
  options.resolution = resolution;
  // No-return beams clear nothing here: on the Intel log (SICK, 81.83 m =
  // no return) clearing them 30 m drew a 83 m x 80 m starburst of free space
  // around a 40 m x 38 m building and cut streaks through its rooms.
  options.no_return_range = 0.0;
  out.grid = world::build_occupancy_map(posed, options);
  return out;
}

}  // namespace sim
