#include "sim/simulator.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>

#include "physics.h"
#include "simulated_robot.h"
#include "sim/seeding.h"

namespace sim {

namespace {

std::vector<RobotConfig> bodies(const std::vector<RobotSetup>& team) {
  std::vector<RobotConfig> out;
  for (const RobotSetup& r : team) out.push_back(r.robot);
  return out;
}

}  // namespace

Simulator::Simulator(SimulatorConfig config)
    : config_(std::move(config)),
      step_s_(1.0 / config_.physics_hz),
      last_step_(std::lround(config_.duration_s * config_.physics_hz)),
      physics_(std::make_unique<Physics>(config_.world, bodies(config_.robots), config_.obstacles, step_s_)) {
  // Programmer errors (parse_simulator_config refuses these in user input).
  assert(config_.physics_hz > 0.0 && config_.duration_s >= 0.0 && !config_.robots.empty());
  for (const RobotSetup& r : config_.robots) {
    assert(r.odometry.rate > 0.0 && r.laser.rate > 0.0 && r.laser.beam_count >= 1);
    assert(r.laser.range_max > 0.0 && r.robot.wheel_base > 0.0 && r.robot.wheel_radius > 0.0);
  }
  assert(std::is_sorted(config_.events.begin(), config_.events.end(),
                        [](const EventConfig& a, const EventConfig& b) { return a.time < b.time; }));
  for (std::size_t k = 0; k < config_.robots.size(); ++k)
    robots_.push_back(std::make_unique<SimulatedRobot>(config_.robots[k], k, config_.seed, config_.duration_s,
                                                       config_.physics_hz, *physics_));
  for (const auto& o : config_.obstacles) {
    assert(!o.waypoints.empty() && o.speed >= 0.0);
    obstacle_paths_.emplace_back(o.waypoints, o.mode);
    obstacle_walked_.push_back(0.0);
    obstacle_moving_.push_back(o.moving_at_start);
  }
}

Simulator::~Simulator() = default;

long Simulator::steps_for_period(double period_s) const {
  return std::max(1L, std::lround(period_s * config_.physics_hz));
}

void Simulator::add_frame_sensor(std::unique_ptr<FrameSensor> sensor, bool on) {
  assert(sensor != nullptr && sensor->period_s() > 0.0);
  if (!on) cameras_off_.insert(sensor->id());
  const long period = steps_for_period(sensor->period_s());
  const long latency = std::lround(sensor->latency_s() * config_.physics_hz);
  frame_sources_.push_back({std::move(sensor), period, latency});
}

void Simulator::add_detection_sensor(std::unique_ptr<DetectionSensor> sensor, bool on) {
  assert(sensor != nullptr && sensor->period_s() > 0.0);
  if (!on) cameras_off_.insert(sensor->id());
  const long period = steps_for_period(sensor->period_s());
  const long latency = std::lround(sensor->latency_s() * config_.physics_hz);
  detection_sources_.push_back({std::move(sensor), period, latency});
}

void Simulator::set_camera_on(const std::string& id, bool on) {
  if (on) cameras_off_.erase(id);
  else cameras_off_.insert(id);
}

void Simulator::set_controller(std::unique_ptr<Controller> controller, std::size_t robot) {
  assert(controller != nullptr && step_ == 0 && !step_emitted_ && pending_.empty());
  robots_.at(robot)->set_controller(std::move(controller));
}

const world::Pose2& Simulator::true_pose(std::size_t robot) const { return robots_.at(robot)->true_pose(); }
const world::Pose2& Simulator::odometry_pose(std::size_t robot) const { return robots_.at(robot)->odometry_pose(); }
const Controller& Simulator::controller(std::size_t robot) const { return robots_.at(robot)->controller(); }

std::string Simulator::description() const {
  return "simulator: " + (config_.world.name.empty() ? std::string("unnamed world") : config_.world.name);
}

std::uint64_t Simulator::rays_cast() const { return physics_->rays_cast(); }

std::optional<world::Measurement> Simulator::next() {
  // Advance lazily, only when this step's measurements are all handed out, so
  // true_pose() and scene() describe the stamp the caller has just seen.
  while (pending_.empty()) {
    if (step_emitted_) {
      if (step_ >= last_step_) return std::nullopt;
      advance_step();
    }
    emit_step();
    step_emitted_ = true;
  }
  world::Measurement m = std::move(pending_.front());
  pending_.pop_front();
  return m;
}

SceneState Simulator::scene() const {
  SceneState s;
  s.stamp = time();
  for (const auto& r : robots_) s.robots.push_back(r->true_pose());
  for (std::size_t i = 0; i < config_.obstacles.size(); ++i) {
    const ObstacleConfig& o = config_.obstacles[i];
    const Eigen::Vector2d p = physics_->obstacle_position(i);
    s.obstacles.push_back({o.name, o.shape, world::Pose2(p.x(), p.y(), o.yaw), o.radius, o.size, o.height, o.color});
  }
  return s;
}

void Simulator::apply_event(const EventConfig& e) {
  world::Event out;
  out.stamp = time();
  out.kind = event_kind_name(e.kind);
  out.x = out.y = std::numeric_limits<double>::quiet_NaN();
  switch (e.kind) {
    case EventConfig::Kind::kKidnap: {
      SimulatedRobot& robot = *robots_.at(e.robot);
      const world::Pose2 from = robot.true_pose();
      std::ostringstream detail;
      detail << "from " << from.x << " " << from.y << " " << from.theta << " to " << e.pose.x << " " << e.pose.y << " "
             << e.pose.theta;
      physics_->teleport_robot(e.pose, e.robot);
      robot.teleported(*physics_);
      out.source = robot.setup().id;
      out.x = e.pose.x, out.y = e.pose.y;
      out.detail = detail.str();
      break;
    }
    case EventConfig::Kind::kCameraOff:
    case EventConfig::Kind::kCameraOn:
      if (e.kind == EventConfig::Kind::kCameraOff) cameras_off_.insert(e.target);
      else cameras_off_.erase(e.target);
      out.source = e.target;
      break;
    case EventConfig::Kind::kObstacleStart:
    case EventConfig::Kind::kObstacleStop:
      for (std::size_t i = 0; i < config_.obstacles.size(); ++i)
        if (config_.obstacles[i].name == e.target) {
          obstacle_moving_[i] = e.kind == EventConfig::Kind::kObstacleStart;
          const Eigen::Vector2d p = physics_->obstacle_position(i);
          out.x = p.x(), out.y = p.y();
        }
      out.source = e.target;
      break;
  }
  pending_.push_back(std::move(out));
}

void Simulator::emit_step() {
  const double now = time();
  while (next_event_ < config_.events.size() &&
         std::ceil(config_.events[next_event_].time * config_.physics_hz - 1e-9) <= static_cast<double>(step_))
    apply_event(config_.events[next_event_++]);

  std::vector<const FrameSource*> frames_due;
  for (const auto& f : frame_sources_)
    if (step_ % f.period_steps == 0 && cameras_off_.count(f.sensor->id()) == 0) frames_due.push_back(&f);
  std::vector<const DetectionSource*> detections_due;
  for (const auto& d : detection_sources_)
    if (step_ % d.period_steps == 0 && cameras_off_.count(d.sensor->id()) == 0) detections_due.push_back(&d);
  const bool cameras_due = !frames_due.empty() || !detections_due.empty();

  for (const auto& robot : robots_) {
    const bool odometry_due = robot->odometry_due(step_);
    const bool laser_due = robot->laser_due(step_);
    if (odometry_due)
      if (auto reported = robot->odometry_reading(now)) pending_.push_back(*reported);
    if (odometry_due || laser_due || cameras_due)
      pending_.push_back(world::GroundTruth{now, robot->true_pose(), robot->index()});
    if (laser_due) pending_.push_back(robot->scan(now, *physics_));
  }
  if (cameras_due) {
    const SceneState s = scene();
    for (const FrameSource* f : frames_due)
      if (auto frame = f->sensor->capture(s)) {
        frame->stamp = now;
        deliver(std::move(*frame), f->latency_steps);
      }
    for (const DetectionSource* d : detections_due)
      if (auto detection = d->sensor->detect(s)) {
        detection->stamp = now;
        deliver(std::move(*detection), d->latency_steps);
      }
  }
  // Late cameras' measurements due now (captured at earlier steps).
  while (!delayed_.empty() && delayed_.front().due_step <= step_) {
    pending_.push_back(std::move(delayed_.front().measurement));
    delayed_.pop_front();
  }
}

void Simulator::deliver(world::Measurement m, long latency_steps) {
  if (latency_steps <= 0) {
    pending_.push_back(std::move(m));
    return;
  }
  // Kept in due order; equal due steps in capture order.
  const long due = step_ + latency_steps;
  auto at = delayed_.end();
  while (at != delayed_.begin() && std::prev(at)->due_step > due) --at;
  delayed_.insert(at, Delayed{due, std::move(m)});
}

void Simulator::advance_step() {
  for (const auto& robot : robots_) robot->drive(time(), step_s_, *physics_);
  for (std::size_t i = 0; i < obstacle_paths_.size(); ++i) {
    if (obstacle_moving_[i]) obstacle_walked_[i] += config_.obstacles[i].speed * step_s_;
    // Steer to where the path says it is next: no drift from float integration.
    const Eigen::Vector2d target = obstacle_paths_[i].position_at(obstacle_walked_[i]);
    physics_->set_obstacle_velocity(i, (target - physics_->obstacle_position(i)) / step_s_);
  }
  physics_->step();
  for (const auto& robot : robots_) robot->moved(*physics_, step_s_);
  ++step_;
  step_emitted_ = false;
}

}  // namespace sim
