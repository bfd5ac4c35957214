#include "sim/controllers.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace sim {

WaypointController::WaypointController(std::vector<Eigen::Vector2d> waypoints, const ControllerConfig& config,
                                       const RobotConfig& robot)
    : waypoints_(std::move(waypoints)), config_(config), robot_(robot) {
  done_ = waypoints_.empty();
}

WheelSpeeds WaypointController::command(double, const world::Pose2& pose) {
  // At most one pass over the list: a loop whose waypoints all lie within
  // the tolerance would otherwise spin here forever.
  for (std::size_t passed = 0; passed < waypoints_.size() && !done_ &&
                               (waypoints_[index_] - pose.translation()).norm() < config_.waypoint_tolerance;
       ++passed) {
    if (index_ + 1 < waypoints_.size()) ++index_;
    else if (config_.loop) index_ = 0;
    else done_ = true;
  }
  if (done_) return {};
  const Eigen::Vector2d to_target = waypoints_[index_] - pose.translation();
  const double distance = to_target.norm();
  const double error = world::angle_difference(std::atan2(to_target.y(), to_target.x()), pose.theta);
  double forward = std::abs(error) < 0.5 * M_PI ? config_.speed * std::cos(error) : 0.0;
  const bool last = index_ + 1 == waypoints_.size() && !config_.loop;
  if (last) forward = std::min(forward, std::sqrt(robot_.max_wheel_acceleration * distance));
  const double turn = config_.heading_gain * error;  // rad/s
  WheelSpeeds w{forward - 0.5 * turn * robot_.wheel_base, forward + 0.5 * turn * robot_.wheel_base};
  // Scale both wheels together so the path's curvature is kept.
  const double largest = std::max(std::abs(w.left), std::abs(w.right));
  if (largest > robot_.max_wheel_speed) {
    w.left *= robot_.max_wheel_speed / largest;
    w.right *= robot_.max_wheel_speed / largest;
  }
  return w;
}

std::vector<Eigen::Vector2d> zigzag_waypoints(const std::vector<Eigen::Vector2d>& polygon, double spacing,
                                              double margin, double direction) {
  assert(polygon.size() >= 3 && spacing > 0.0);
  const double c = std::cos(direction), s = std::sin(direction);
  // In the sweep frame the lines run along u; v counts across them.
  std::vector<Eigen::Vector2d> local;
  for (const auto& p : polygon) local.emplace_back(c * p.x() + s * p.y(), -s * p.x() + c * p.y());
  double v_lo = local[0].y(), v_hi = local[0].y();
  for (const auto& p : local) v_lo = std::min(v_lo, p.y()), v_hi = std::max(v_hi, p.y());
  v_lo += margin;
  v_hi -= margin;
  if (v_hi < v_lo) v_lo = v_hi = 0.5 * (v_lo + v_hi);
  const int lines = 1 + static_cast<int>(std::ceil((v_hi - v_lo) / spacing - 1e-9));
  std::vector<Eigen::Vector2d> out;
  bool forward = true;
  for (int k = 0; k < lines; ++k) {
    const double v = lines == 1 ? 0.5 * (v_lo + v_hi) : v_lo + (v_hi - v_lo) * k / (lines - 1);
    double u_lo = INFINITY, u_hi = -INFINITY;
    for (std::size_t i = 0; i < local.size(); ++i) {
      const Eigen::Vector2d& a = local[i];
      const Eigen::Vector2d& b = local[(i + 1) % local.size()];
      if ((a.y() > v) == (b.y() > v)) continue;
      const double u = a.x() + (v - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      u_lo = std::min(u_lo, u), u_hi = std::max(u_hi, u);
    }
    if (!(u_lo <= u_hi)) continue;  // the line misses the polygon (only at a vertex)
    u_lo += margin;
    u_hi -= margin;
    if (u_hi < u_lo) u_lo = u_hi = 0.5 * (u_lo + u_hi);
    const double first = forward ? u_lo : u_hi, second = forward ? u_hi : u_lo;
    for (double u : {first, second}) out.emplace_back(c * u - s * v, s * u + c * v);
    forward = !forward;
  }
  return out;
}

WheelSpeeds ScriptedController::command(double time_s, const world::Pose2&) {
  double end = 0.0;
  for (const auto& segment : segments_) {
    end += segment.duration;
    // A small tolerance: step times are sums of 1/physics_hz.
    if (time_s < end - 1e-9) return {segment.left_speed, segment.right_speed};
  }
  done_ = true;
  return {};
}

SequenceController::SequenceController(const std::vector<ControllerConfig>& steps, const RobotConfig& robot) {
  for (const auto& step : steps) steps_.push_back(make_controller(step, robot));
}

WheelSpeeds SequenceController::command(double time_s, const world::Pose2& pose) {
  while (current_ < steps_.size()) {
    const WheelSpeeds w = steps_[current_]->command(time_s - step_start_s_, pose);
    if (!steps_[current_]->done()) return w;
    // Done this step: the next one takes over at once, from this instant.
    ++current_;
    step_start_s_ = time_s;
  }
  return {};
}

std::unique_ptr<Controller> make_controller(const ControllerConfig& config, const RobotConfig& robot) {
  switch (config.type) {
    case ControllerConfig::Type::kWaypoints:
      return std::make_unique<WaypointController>(config.waypoints, config, robot);
    case ControllerConfig::Type::kZigzag:
      return std::make_unique<WaypointController>(
          zigzag_waypoints(config.polygon, config.zigzag_spacing, config.zigzag_margin, config.zigzag_direction),
          config, robot);
    case ControllerConfig::Type::kScripted:
      return std::make_unique<ScriptedController>(config.segments);
    case ControllerConfig::Type::kSequence:
      return std::make_unique<SequenceController>(config.steps, robot);
    case ControllerConfig::Type::kNone:
      break;
  }
  return std::make_unique<IdleController>();
}

}  // namespace sim
