#include "sim/simulator.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>

#include "physics.h"
#include "sim/seeding.h"

namespace sim {

Simulator::Simulator(SimulatorConfig config)
    : config_(std::move(config)),
      step_s_(1.0 / config_.physics_hz),
      last_step_(std::lround(config_.duration_s * config_.physics_hz)),
      odometry_period_steps_(steps_for_period(1.0 / config_.odometry.rate)),
      laser_period_steps_(steps_for_period(1.0 / config_.laser.rate)),
      physics_(std::make_unique<Physics>(config_.world, config_.robot, config_.obstacles, step_s_)),
      controller_(make_controller(config_.controller, config_.robot)),
      true_pose_(physics_->robot_pose()),
      encoders_(config_.odometry.encoders, config_.robot),
      thrun_(config_.odometry.thrun),
      laser_noise_(config_.laser.noise, config_.laser.range_max),
      odometry_rng_(derive_seed(config_.seed, "odometry")),
      odometry_faults_(schedule_odometry_faults(config_.odometry.faults, 0.0, config_.duration_s,
                                                derive_seed(config_.seed, "odometry_faults"))),
      laser_rng_(derive_seed(config_.seed, "laser")) {
  // Programmer errors (parse_simulator_config refuses these in user input).
  assert(config_.physics_hz > 0.0 && config_.duration_s >= 0.0);
  assert(config_.odometry.rate > 0.0 && config_.laser.rate > 0.0 && config_.laser.beam_count >= 1);
  assert(config_.laser.range_max > 0.0 && config_.robot.wheel_base > 0.0 && config_.robot.wheel_radius > 0.0);
  assert(std::is_sorted(config_.events.begin(), config_.events.end(),
                        [](const EventConfig& a, const EventConfig& b) { return a.time < b.time; }));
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

void Simulator::set_controller(std::unique_ptr<Controller> controller) {
  assert(controller != nullptr && step_ == 0 && !step_emitted_ && pending_.empty());
  controller_ = std::move(controller);
}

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
  s.robot = true_pose_;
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
      std::ostringstream detail;
      detail << "from " << true_pose_.x << " " << true_pose_.y << " " << true_pose_.theta << " to " << e.pose.x << " "
             << e.pose.y << " " << e.pose.theta;
      physics_->teleport_robot(e.pose);
      true_pose_ = physics_->robot_pose();
      out.source = "robot";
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

void Simulator::update_odometry_reading() {
  switch (config_.odometry.model) {
    case OdometryNoiseConfig::Model::kEncoders:
      odometry_pose_ = encoders_.pose();
      break;
    case OdometryNoiseConfig::Model::kThrun:
      odometry_pose_ = odometry_pose_ * thrun_.perturb(motion_since_reading_, odometry_rng_);
      break;
    case OdometryNoiseConfig::Model::kNone:
      odometry_pose_ = odometry_pose_ * motion_since_reading_;
      break;
  }
  motion_since_reading_ = world::Pose2();
}

void Simulator::emit_step() {
  const double now = time();
  while (next_event_ < config_.events.size() &&
         std::ceil(config_.events[next_event_].time * config_.physics_hz - 1e-9) <= static_cast<double>(step_))
    apply_event(config_.events[next_event_++]);

  const bool odometry_due = step_ % odometry_period_steps_ == 0;
  const bool laser_due = config_.laser.enabled && step_ % laser_period_steps_ == 0;
  std::vector<const FrameSource*> frames_due;
  for (const auto& f : frame_sources_)
    if (step_ % f.period_steps == 0 && cameras_off_.count(f.sensor->id()) == 0) frames_due.push_back(&f);
  std::vector<const DetectionSource*> detections_due;
  for (const auto& d : detection_sources_)
    if (step_ % d.period_steps == 0 && cameras_off_.count(d.sensor->id()) == 0) detections_due.push_back(&d);

  if (odometry_due) {
    update_odometry_reading();
    // odometry_pose_ stays the model's; the faults change what is reported.
    if (auto reported = odometry_faults_.apply(world::OdometryReading{now, odometry_pose_}))
      pending_.push_back(*reported);
  }
  const bool cameras_due = !frames_due.empty() || !detections_due.empty();
  if (odometry_due || laser_due || cameras_due) pending_.push_back(world::GroundTruth{now, true_pose_});
  if (laser_due) pending_.push_back(scan());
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

world::LaserScan Simulator::scan() {
  const LaserConfig& c = config_.laser;
  world::LaserScan s;
  s.stamp = time();
  s.range_min = c.range_min;
  s.range_max = c.range_max;
  s.sensor_pose = c.mount;
  // A full circle would repeat its first beam at the end: spread n beams over n gaps.
  const bool full_circle = c.field_of_view >= 2.0 * M_PI - 1e-9;
  const int gaps = full_circle ? c.beam_count : c.beam_count - 1;
  s.angle_increment = gaps > 0 ? c.field_of_view / gaps : 0.0;
  s.angle_min = c.beam_count > 1 ? -0.5 * c.field_of_view : 0.0;
  if (beam_directions_.empty())
    for (int i = 0; i < c.beam_count; ++i) {
      const double a = s.beam_angle(static_cast<std::size_t>(i));
      beam_directions_.emplace_back(std::cos(a), std::sin(a));
    }
  const world::Pose2 sensor = true_pose_ * c.mount;
  // One rotation per scan instead of a sine and cosine per beam (a tenth of the laser's cost).
  const double cs = std::cos(sensor.theta), sn = std::sin(sensor.theta);
  s.ranges.resize(static_cast<std::size_t>(c.beam_count));
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    const Eigen::Vector2d& d = beam_directions_[i];
    const Eigen::Vector2d direction(cs * d.x() - sn * d.y(), sn * d.x() + cs * d.y());
    const std::optional<double> hit = physics_->cast_ray(sensor.translation(), direction, c.range_max);
    s.ranges[i] = static_cast<float>(laser_noise_.sample(hit ? *hit : c.range_max, laser_rng_));
  }
  return s;
}

void Simulator::advance_step() {
  const WheelSpeeds wanted = controller_->command(time(), true_pose_);
  const RobotConfig& r = config_.robot;
  const double max_change = r.max_wheel_acceleration * step_s_;
  auto approach = [&](double current, double target) {
    target = std::clamp(target, -r.max_wheel_speed, r.max_wheel_speed);
    return current + std::clamp(target - current, -max_change, max_change);
  };
  wheels_ = {approach(wheels_.left, wanted.left), approach(wheels_.right, wanted.right)};
  physics_->set_robot_velocity(0.5 * (wheels_.left + wheels_.right), (wheels_.right - wheels_.left) / r.wheel_base);

  for (std::size_t i = 0; i < obstacle_paths_.size(); ++i) {
    if (obstacle_moving_[i]) obstacle_walked_[i] += config_.obstacles[i].speed * step_s_;
    // Steer to where the path says it is next: no drift from float integration.
    const Eigen::Vector2d target = obstacle_paths_[i].position_at(obstacle_walked_[i]);
    physics_->set_obstacle_velocity(i, (target - physics_->obstacle_position(i)) / step_s_);
  }

  physics_->step();
  const world::Pose2 before = true_pose_;
  true_pose_ = physics_->robot_pose();
  motion_since_reading_ = motion_since_reading_ * before.between(true_pose_);
  // The wheels turn as commanded even when a wall stops the body: they slip.
  encoders_.advance(wheels_.left * step_s_, wheels_.right * step_s_, odometry_rng_);
  ++step_;
  step_emitted_ = false;
}

}  // namespace sim
