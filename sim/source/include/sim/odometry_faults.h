#pragma once
// Odometry that lies (issue 16): faults real wheel odometry has and the
// noise models do not make, injected into any stream of odometry readings,
// the simulator's (`odometry.faults`) or a log player's
// (`--log-option odometry_faults=...`), so the same schedule reaches the
// filter either way.
//
// Each fault acts on the increment between two consecutive readings, d =
// previous⁻¹ ⊕ current (the only thing consumers use, world/measurements.h);
// the faulty pose integrates the faulty increments:
// - sign flip (a stretch): the increment reported as (-dx, -dy, -dtheta), the
//   motion opposite to the real one;
// - stall (a stretch): zero increments, whatever the wheels did;
// - gap (a stretch): no readings at all; the first one after the gap carries
//   the whole motion (as a reading after a dropped connection does);
// - jump (instantaneous): one reading's increment composed with an offset of
//   `translation` metres in a uniform direction and `rotation` radians of
//   either sign.
// A reading belongs to a stretch when start <= stamp < end. Where stretches
// of different kinds overlap, gap wins over stall over sign flip.

#include <cstdint>
#include <optional>
#include <vector>

#include "world/measurements.h"
#include "world/yaml_reader.h"

namespace sim {

// When faults of one kind happen: either `count` of them, one placed
// uniformly in each of `count` equal slots of the stream (so they never
// overlap and spread over the whole run), or a Poisson process of
// `rate_per_minute` (stream time; the next fault starts after the previous
// one ended). Neither: none.
struct FaultTiming {
  int count = 0;
  double rate_per_minute = 0.0;
  bool enabled() const { return count > 0 || rate_per_minute > 0.0; }
};

struct FaultStretchConfig {
  FaultTiming timing;
  double min_duration = 1.0;  // s, uniform in [min, max]
  double max_duration = 5.0;  // s
};

struct FaultJumpConfig {
  FaultTiming timing;
  double min_translation = 0.0;  // m, uniform in [min, max]
  double max_translation = 0.5;  // m
  double min_rotation = 0.0;     // rad, magnitude uniform in [min, max], random sign
  double max_rotation = 0.3;     // rad
};

struct OdometryFaultsConfig {
  FaultStretchConfig sign_flips, stalls, gaps;
  FaultJumpConfig jumps;
  bool any() const {
    return sign_flips.timing.enabled() || stalls.timing.enabled() || gaps.timing.enabled() || jumps.timing.enabled();
  }
};

// Strict YAML (keys sign_flips, stalls, gaps: {count | rate_per_minute,
// duration: [min, max]}; jumps: {count | rate_per_minute, translation: [min,
// max], rotation: [min, max]}): an unknown key, count with rate_per_minute,
// a negative count or rate, a range that is not [min, max] with 0 <= min <=
// max (durations > 0; rotation <= pi) throw world::InputError naming the key.
OdometryFaultsConfig parse_odometry_faults(const world::YamlNode& node);

struct OdometryFault {
  enum class Kind { kSignFlip, kStall, kGap, kJump };
  Kind kind = Kind::kSignFlip;
  double start = 0.0;  // s, stream time
  double end = 0.0;    // s; == start for a jump
  world::Pose2 offset;  // a jump's offset (robot frame of the increment's end)
};
const char* fault_kind_name(OdometryFault::Kind kind);

// The faults over [begin, end] of stream time, sorted by start, drawn from
// `seed` only (each kind from its own engine, so adding jumps does not move
// the sign flips).
std::vector<OdometryFault> schedule_odometry_faults(const OdometryFaultsConfig& config, double begin, double end,
                                                    std::uint64_t seed);

class OdometryFaultInjector {
 public:
  explicit OdometryFaultInjector(std::vector<OdometryFault> schedule);
  // The reading as the faulty odometry reports it (same stamp); nothing
  // inside a gap. Stamps must not decrease from call to call.
  std::optional<world::OdometryReading> apply(const world::OdometryReading& reading);
  const std::vector<OdometryFault>& schedule() const { return schedule_; }
  // Readings changed (flipped, stalled, jumped) and dropped (gaps) so far.
  std::size_t readings_changed() const { return changed_; }
  std::size_t readings_dropped() const { return dropped_; }

 private:
  std::vector<OdometryFault> schedule_;
  std::size_t next_jump_ = 0;  // index into jumps_
  std::vector<OdometryFault> jumps_;
  bool started_ = false;
  world::Pose2 last_input_, reported_;
  std::size_t changed_ = 0, dropped_ = 0;
};

// For the log players: the faults scheduled over the stream's time span
// applied to its odometry readings in place (dropped ones removed); returns
// the injector with the schedule and its counts.
OdometryFaultInjector apply_odometry_faults(std::vector<world::Measurement>& stream,
                                            const OdometryFaultsConfig& config, std::uint64_t seed);

}  // namespace sim
