#pragma once
// Ready-made simulator set-ups shared by tests, benchmarks and tools (as
// Box2D's shared/ scenes are), so they all exercise the same run.

#include <cstdint>

#include "sim/config.h"

namespace sim {

// The default office (world::make_office()): the robot drives the corridor
// from west to east by waypoints at 0.4 m/s with a person (circle) and a
// trolley (box) walking ping-pong along it; Pioneer defaults, laser 181
// beams at 10 Hz, encoder odometry at 20 Hz, 100 Hz physics, all noise on.
SimulatorConfig office_patrol_config(std::uint64_t seed, double duration_s);

}  // namespace sim
