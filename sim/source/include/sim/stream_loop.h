#pragma once
// The one loop that pulls a source (DESIGN.md): each measurement of the
// stream goes to every consumer, in the order they are listed. `dsmcl run`,
// `replay` and `calibrate` (and the sweep's workers, which are `dsmcl run`)
// differ only in their source and their consumers (scenarios/); the tests
// and benchmarks of the sources use it too. Here, beside the source
// interface, so that everything that has a source has the loop.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <vector>

#include "sim/source.h"
#include "world/measurements.h"

namespace sim {

class StreamConsumer {
 public:
  virtual ~StreamConsumer() = default;
  // false: the stream ends before `m` (a stop time has passed). Asked of
  // every consumer before any of them is given `m`.
  virtual bool accepts(const world::Measurement& /*m*/) const { return true; }
  virtual void consume(const world::Measurement& m) = 0;
  // It has what it came for (the calibration drive is through): nothing more
  // is pulled, not even the measurement already in hand.
  virtual bool done() const { return false; }
};

enum class StreamEnd {
  kSourceEnded,  // the source had nothing more
  kRefused,      // a consumer did not accept the next measurement
  kDone,         // a consumer was done
  kInterrupted,  // `stop` turned true
};

// Charges the wall time since its previous lap to one stage of a profile,
// so every second of a run lands in exactly one (scenarios/run_profile.h).
class StageClock {
 public:
  explicit StageClock(std::chrono::steady_clock::time_point start) : last_(start) {}
  void lap(double& stage) {
    const auto now = std::chrono::steady_clock::now();
    stage += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  std::chrono::steady_clock::time_point last_;
};

struct LoopOptions {
  // Polled once per measurement (tools/interrupt.h sets it on SIGINT or
  // SIGTERM). Null: never.
  const std::atomic<bool>* stop = nullptr;
  // With a clock, the time in the source's next() is lapped to `source_s`.
  StageClock* clock = nullptr;
  double* source_s = nullptr;
};

// Pulls `source` and hands each measurement to `consumers` until the source
// ends, a consumer refuses one or is done, or `stop` turns true.
StreamEnd run_loop(MeasurementSource& source, const std::vector<StreamConsumer*>& consumers,
                   const LoopOptions& options = {});

// `f(measurement)` for each measurement of `source` to its end (through run_loop).
template <class F>
void for_each_measurement(MeasurementSource& source, F&& f) {
  struct Each : StreamConsumer {
    explicit Each(F& f) : f_(f) {}
    void consume(const world::Measurement& m) override { f_(m); }
    F& f_;
  } each(f);
  run_loop(source, {&each});
}

}  // namespace sim
