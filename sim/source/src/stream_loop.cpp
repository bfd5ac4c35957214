#include "sim/stream_loop.h"

#include <algorithm>
#include <optional>

namespace sim {

StreamEnd run_loop(MeasurementSource& source, const std::vector<StreamConsumer*>& consumers,
                   const LoopOptions& options) {
  const auto any_done = [&] {
    return std::any_of(consumers.begin(), consumers.end(), [](const StreamConsumer* c) { return c->done(); });
  };
  for (;;) {
    const std::optional<world::Measurement> m = source.next();
    if (options.clock && options.source_s) options.clock->lap(*options.source_s);
    if (!m) return StreamEnd::kSourceEnded;
    if (options.stop && options.stop->load(std::memory_order_relaxed)) return StreamEnd::kInterrupted;
    // The source may have moved on inside next() (a controller's route).
    if (any_done()) return StreamEnd::kDone;
    for (const StreamConsumer* c : consumers)
      if (!c->accepts(*m)) return StreamEnd::kRefused;
    for (StreamConsumer* c : consumers) c->consume(*m);
    if (any_done()) return StreamEnd::kDone;
  }
}

}  // namespace sim
