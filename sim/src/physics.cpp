#include "physics.h"

#include <box2d/box2d.h>

#include <cassert>
#include <cmath>

#include "sim/convex_pieces.h"
#include "static_ray_index.h"
#include "world/geometry.h"

namespace sim {
namespace {

b2Vec2 to_b2(const Eigen::Vector2d& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }

// Closest hit, skipping the robot. Returning the fraction clips the rest of
// the query to it, so farther fixtures are never tested (Box2D's "closest" mode).
class ClosestHit : public b2RayCastCallback {
 public:
  explicit ClosestHit(const b2Body* ignored) : ignored_(ignored) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (fixture->GetBody() == ignored_) return -1.0f;  // filter out, continue
    hit = true;
    closest_fraction = fraction;
    return fraction;
  }
  bool hit = false;
  float closest_fraction = 1.0f;

 private:
  const b2Body* ignored_;
};

}  // namespace

Physics::Physics(const world::WorldGeometry& world, const std::vector<RobotConfig>& robots,
                 const std::vector<ObstacleConfig>& obstacles, double step_s)
    : world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))), step_s_(static_cast<float>(step_s)) {
  b2BodyDef static_def;
  static_def.type = b2_staticBody;
  b2Body* walls = world_->CreateBody(&static_def);
  for (const auto& footprint : world.footprints())
    for (const auto& piece : convex_pieces(footprint.vertices, b2_maxPolygonVertices)) {
      // Box2D welds vertices closer than half a linear slop and, left with a
      // degenerate hull, silently makes a 2 x 2 m box: weld and check first.
      std::vector<Eigen::Vector2d> welded;
      for (const auto& v : piece) {
        bool unique = true;
        for (const auto& w : welded) unique = unique && (v - w).norm() > b2_linearSlop;
        if (unique) welded.push_back(v);
      }
      if (welded.size() < 3 || std::abs(world::signed_area(welded)) < 1e-6) continue;
      std::vector<b2Vec2> points;
      for (const auto& v : welded) points.push_back(to_b2(v));
      b2PolygonShape shape;
      shape.Set(points.data(), static_cast<int32>(points.size()));
      walls->CreateFixture(&shape, 0.0f);
      ++static_pieces_;
    }
  walls_index_ = std::make_unique<StaticRayIndex>(*walls);

  for (const RobotConfig& robot : robots) {
    b2BodyDef robot_def;
    robot_def.type = b2_dynamicBody;
    robot_def.position = {static_cast<float>(robot.start.x), static_cast<float>(robot.start.y)};
    robot_def.angle = static_cast<float>(robot.start.theta);
    robot_def.allowSleep = false;
    robot_def.bullet = true;  // no tunnelling through a moving obstacle either
    b2Body* body = world_->CreateBody(&robot_def);
    b2CircleShape disc;
    const double radius = robot.description.footprint_radius;
    disc.m_radius = static_cast<float>(radius);
    b2FixtureDef robot_fixture;
    robot_fixture.shape = &disc;
    robot_fixture.density = static_cast<float>(robot.mass / (M_PI * radius * radius));
    robot_fixture.friction = 0.3f;
    body->CreateFixture(&robot_fixture);
    robots_.push_back(body);
    robot_reach_.push_back(radius);
  }

  for (const auto& o : obstacles) {
    b2BodyDef def;
    def.type = b2_kinematicBody;
    def.position = to_b2(o.waypoints.front());
    def.angle = o.shape == ObstacleConfig::Shape::kBox ? static_cast<float>(o.yaw) : 0.0f;
    def.allowSleep = false;
    b2Body* body = world_->CreateBody(&def);
    if (o.shape == ObstacleConfig::Shape::kCircle) {
      b2CircleShape c;
      c.m_radius = static_cast<float>(o.radius);
      body->CreateFixture(&c, 1.0f);
      obstacle_reach_.push_back(o.radius);
    } else {
      b2PolygonShape box;
      box.SetAsBox(static_cast<float>(0.5 * o.size.x()), static_cast<float>(0.5 * o.size.y()));
      body->CreateFixture(&box, 1.0f);
      obstacle_reach_.push_back(0.5 * o.size.norm());
    }
    obstacles_.push_back(body);
  }
}

Physics::~Physics() = default;

void Physics::set_robot_velocity(double forward, double angular, std::size_t robot) {
  b2Body* body = robots_.at(robot);
  const float heading = body->GetAngle();
  body->SetLinearVelocity(
      {static_cast<float>(forward) * std::cos(heading), static_cast<float>(forward) * std::sin(heading)});
  body->SetAngularVelocity(static_cast<float>(angular));
}

void Physics::set_obstacle_velocity(std::size_t index, const Eigen::Vector2d& velocity) {
  obstacles_.at(index)->SetLinearVelocity(to_b2(velocity));
}

void Physics::step() {
  world_->Step(step_s_, 8, 3);
  // Box2D lets the body angle grow without bound; in float, small turns would
  // be rounded away after many laps (at 1000 rad one ulp is 6e-5 rad), so wrap it.
  for (b2Body* robot : robots_) {
    const float angle = robot->GetAngle();
    if (std::abs(angle) > b2_pi)
      robot->SetTransform(robot->GetPosition(), static_cast<float>(world::normalize_angle(angle)));
  }
}

world::Pose2 Physics::robot_pose(std::size_t robot) const {
  const b2Body* body = robots_.at(robot);
  const b2Vec2 p = body->GetPosition();
  return {p.x, p.y, body->GetAngle()};
}

void Physics::teleport_robot(const world::Pose2& pose, std::size_t robot) {
  b2Body* body = robots_.at(robot);
  body->SetTransform({static_cast<float>(pose.x), static_cast<float>(pose.y)}, static_cast<float>(pose.theta));
  body->SetLinearVelocity({0.0f, 0.0f});
  body->SetAngularVelocity(0.0f);
}

Eigen::Vector2d Physics::obstacle_position(std::size_t index) const {
  const b2Vec2 p = obstacles_.at(index)->GetPosition();
  return {p.x, p.y};
}

std::optional<double> Physics::cast_ray(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                        double max_range, std::size_t from) const {
  assert(max_range > 0.0);
  ++rays_cast_;
  const Eigen::Vector2d end = origin + max_range * direction;
  ClosestHitFold fold;
  fold.input = {to_b2(origin), to_b2(end), 1.0f};
  // The few moving obstacles first (a near one ends the walls' grid walk
  // sooner), each unless the ray misses a grown box around it, so that it
  // could not have hit; then the team's other robots, likewise. Robot
  // `from`'s disc is never tested: the tree query's callback filters it out
  // without clipping the ray, so it cannot change the answer. Why this is
  // the tree query's answer: static_ray_index.cpp.
  const RaySegment ray(fold.input);
  for (std::size_t i = 0; i < obstacles_.size() && !fold.done(); ++i) {
    const b2Body* o = obstacles_[i];
    const double reach = obstacle_reach_[i] + kRayBoxMargin;
    const b2Vec2 c = o->GetPosition();
    if (ray.meets({c.x - reach, c.y - reach, c.x + reach, c.y + reach}, fold.input.maxFraction))
      fold.test(*o->GetFixtureList()->GetShape(), o->GetTransform());
  }
  for (std::size_t k = 0; k < robots_.size() && !fold.done(); ++k) {
    if (k == from) continue;
    const b2Body* r = robots_[k];
    const double reach = robot_reach_[k] + kRayBoxMargin;
    const b2Vec2 c = r->GetPosition();
    if (ray.meets({c.x - reach, c.y - reach, c.x + reach, c.y + reach}, fold.input.maxFraction))
      fold.test(*r->GetFixtureList()->GetShape(), r->GetTransform());
  }
  if (!fold.done()) walls_index_->cast(ray, fold);
  if (!fold.hit) return std::nullopt;
  return static_cast<double>(fold.input.maxFraction) * max_range;
}

std::optional<double> Physics::cast_ray_reference(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                                  double max_range, std::size_t from) const {
  assert(max_range > 0.0);
  ClosestHit hit(robots_.at(from));
  const Eigen::Vector2d end = origin + max_range * direction;
  world_->RayCast(&hit, to_b2(origin), to_b2(end));
  if (!hit.hit) return std::nullopt;
  return static_cast<double>(hit.closest_fraction) * max_range;
}

}  // namespace sim
