#include "sim/odometry_faults.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "world/random.h"

namespace sim {

namespace {

// [min, max] with lo <= min <= max <= hi (and min > 0 when positive_min).
std::pair<double, double> parse_range(const world::YamlNode& n, double hi, bool positive_min) {
  const std::vector<double> v = n.as_doubles();
  if (v.size() != 2) n.fail("expected [min, max]");
  if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || v[0] < 0.0 || v[1] < v[0] || v[1] > hi ||
      (positive_min && v[0] <= 0.0))
    n.fail(std::string("expected [min, max] with ") + (positive_min ? "0 < min" : "0 <= min") + " <= max" +
           (std::isfinite(hi) ? " <= " + std::to_string(hi) : std::string()));
  return {v[0], v[1]};
}

FaultTiming parse_timing(const world::YamlNode& n) {
  FaultTiming t;
  if (n.has("count") && n.has("rate_per_minute")) n["rate_per_minute"].fail("expected count or rate_per_minute, not both");
  if (auto v = n.child("count")) {
    t.count = v->as_int();
    if (t.count < 0) v->fail("expected a count >= 0");
  }
  if (auto v = n.child("rate_per_minute")) t.rate_per_minute = world::non_negative(*v);
  return t;
}

FaultStretchConfig parse_stretch(const world::YamlNode& n) {
  n.expect_map();
  n.allow_only({"count", "rate_per_minute", "duration"});
  FaultStretchConfig c;
  c.timing = parse_timing(n);
  if (auto v = n.child("duration")) std::tie(c.min_duration, c.max_duration) = parse_range(*v, INFINITY, true);
  return c;
}

FaultJumpConfig parse_jump(const world::YamlNode& n) {
  n.expect_map();
  n.allow_only({"count", "rate_per_minute", "translation", "rotation"});
  FaultJumpConfig c;
  c.timing = parse_timing(n);
  if (auto v = n.child("translation")) std::tie(c.min_translation, c.max_translation) = parse_range(*v, INFINITY, false);
  if (auto v = n.child("rotation")) std::tie(c.min_rotation, c.max_rotation) = parse_range(*v, M_PI, false);
  return c;
}

double uniform_in(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * world::uniform01(rng); }

// Start times and durations: `count` in equal slots, or a Poisson process.
// `draw_duration` returns 0 for jumps.
template <typename DrawDuration>
std::vector<std::pair<double, double>> place(const FaultTiming& t, double begin, double end, std::mt19937_64& rng,
                                             DrawDuration draw_duration) {
  std::vector<std::pair<double, double>> out;
  const double span = end - begin;
  if (!(span > 0.0)) return out;
  if (t.count > 0) {
    const double slot = span / t.count;
    for (int i = 0; i < t.count; ++i) {
      const double d = std::min(draw_duration(), slot);
      const double start = begin + i * slot + (slot - d) * world::uniform01(rng);
      out.emplace_back(start, start + d);
    }
  } else if (t.rate_per_minute > 0.0) {
    const double mean_wait = 60.0 / t.rate_per_minute;
    double at = begin;
    for (;;) {
      at += -mean_wait * std::log1p(-world::uniform01(rng));  // exponential wait
      if (at >= end) break;
      const double d = draw_duration();
      out.emplace_back(at, at + d);
      at += d;
    }
  }
  return out;
}

bool inside(const std::vector<OdometryFault>& s, OdometryFault::Kind kind, double stamp) {
  for (const OdometryFault& f : s)
    if (f.kind == kind && f.start <= stamp && stamp < f.end) return true;
  return false;
}

}  // namespace

OdometryFaultsConfig parse_odometry_faults(const world::YamlNode& node) {
  node.expect_map();
  node.allow_only({"sign_flips", "stalls", "gaps", "jumps"});
  OdometryFaultsConfig c;
  if (auto v = node.child("sign_flips")) c.sign_flips = parse_stretch(*v);
  if (auto v = node.child("stalls")) c.stalls = parse_stretch(*v);
  if (auto v = node.child("gaps")) c.gaps = parse_stretch(*v);
  if (auto v = node.child("jumps")) c.jumps = parse_jump(*v);
  return c;
}

const char* fault_kind_name(OdometryFault::Kind kind) {
  switch (kind) {
    case OdometryFault::Kind::kSignFlip: return "sign_flip";
    case OdometryFault::Kind::kStall: return "stall";
    case OdometryFault::Kind::kGap: return "gap";
    case OdometryFault::Kind::kJump: return "jump";
  }
  return "?";
}

std::vector<OdometryFault> schedule_odometry_faults(const OdometryFaultsConfig& c, double begin, double end,
                                                    std::uint64_t seed) {
  std::vector<OdometryFault> out;
  auto stretches = [&](const FaultStretchConfig& s, OdometryFault::Kind kind) {
    std::mt19937_64 rng(world::splitmix64(seed ^ world::splitmix64(static_cast<std::uint64_t>(kind) + 1)));  // one engine a fault kind
    for (const auto& [a, b] : place(s.timing, begin, end, rng, [&] { return uniform_in(rng, s.min_duration, s.max_duration); }))
      out.push_back({kind, a, b, {}});
  };
  stretches(c.sign_flips, OdometryFault::Kind::kSignFlip);
  stretches(c.stalls, OdometryFault::Kind::kStall);
  stretches(c.gaps, OdometryFault::Kind::kGap);
  const auto jump_kind = static_cast<std::uint64_t>(OdometryFault::Kind::kJump);
  std::mt19937_64 rng(world::splitmix64(seed ^ world::splitmix64(jump_kind + 1)));
  for (const auto& [a, b] : place(c.jumps.timing, begin, end, rng, [] { return 0.0; })) {
    (void)b;
    const FaultJumpConfig& j = c.jumps;
    const double distance = uniform_in(rng, j.min_translation, j.max_translation);
    const double direction = uniform_in(rng, -M_PI, M_PI);
    const double rotation = uniform_in(rng, j.min_rotation, j.max_rotation) * (world::uniform01(rng) < 0.5 ? -1.0 : 1.0);
    out.push_back({OdometryFault::Kind::kJump, a, a,
                   world::Pose2(distance * std::cos(direction), distance * std::sin(direction), rotation)});
  }
  std::stable_sort(out.begin(), out.end(), [](const OdometryFault& x, const OdometryFault& y) { return x.start < y.start; });
  return out;
}

OdometryFaultInjector::OdometryFaultInjector(std::vector<OdometryFault> schedule) : schedule_(std::move(schedule)) {
  for (const OdometryFault& f : schedule_)
    if (f.kind == OdometryFault::Kind::kJump) jumps_.push_back(f);
}

std::optional<world::OdometryReading> OdometryFaultInjector::apply(const world::OdometryReading& reading) {
  if (!started_) {
    // The first reading has no increment: it sets both frames' origin.
    started_ = true;
    last_input_ = reading.pose;
    reported_ = reading.pose;
  }
  world::Pose2 d = last_input_.between(reading.pose);
  last_input_ = reading.pose;
  const double t = reading.stamp;
  bool changed = false;
  if (inside(schedule_, OdometryFault::Kind::kGap, t)) {
    // Dead reckoning goes on; nothing is reported.
    reported_ = changed_ == 0 ? reading.pose : reported_.compose(d);
    ++dropped_;
    return std::nullopt;
  }
  if (inside(schedule_, OdometryFault::Kind::kStall, t)) {
    d = world::Pose2();
    changed = true;
  } else if (inside(schedule_, OdometryFault::Kind::kSignFlip, t)) {
    d = world::Pose2(-d.x, -d.y, -d.theta);
    changed = true;
  }
  for (; next_jump_ < jumps_.size() && jumps_[next_jump_].start <= t; ++next_jump_) {
    d = d.compose(jumps_[next_jump_].offset);
    changed = true;
  }
  if (changed) ++changed_;
  // Until a fault changed an increment the reading passes through exactly
  // (composing the increments back would round: the golden hash moved).
  reported_ = changed_ == 0 ? reading.pose : reported_.compose(d);
  return world::OdometryReading{reading.stamp, reported_};
}

OdometryFaultInjector apply_odometry_faults(std::vector<world::Measurement>& stream, const OdometryFaultsConfig& config,
                                            std::uint64_t seed) {
  if (stream.empty() || !config.any()) return OdometryFaultInjector({});
  OdometryFaultInjector injector(
      schedule_odometry_faults(config, world::stamp_of(stream.front()), world::stamp_of(stream.back()), seed));
  std::vector<world::Measurement> out;
  out.reserve(stream.size());
  for (world::Measurement& m : stream) {
    if (auto* od = std::get_if<world::OdometryReading>(&m)) {
      if (auto faulty = injector.apply(*od)) out.emplace_back(*faulty);
    } else {
      out.push_back(std::move(m));
    }
  }
  stream.swap(out);
  return injector;
}

}  // namespace sim
