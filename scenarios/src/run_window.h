#pragma once
// Where a run is in its stream (private to the runner): the first consumer
// the run attaches, so the others can ask for seconds from the start.

#include "scenarios/recorder.h"
#include "sim/stream_loop.h"

namespace scenarios {

// Where the run is in its stream. Stop and snapshot times count from the
// first stamp (a log's stamps are epoch seconds).
class RunWindow : public sim::StreamConsumer {
 public:
  // `stop_at_s` < 0: no stop time (the source's end ends the run).
  RunWindow(RunRecorder& recorder, RunInfo& info, double stop_at_s) : rec_(recorder), info_(info), stop_at_s_(stop_at_s) {}
  bool accepts(const world::Measurement& m) const override;
  void consume(const world::Measurement& m) override;
  // Seconds from the first stamp.
  double rel(double stamp) const { return stamp - info_.start_stamp; }
  // The latest stamp so far (a late camera's observation carries its earlier capture stamp).
  double last_stamp() const { return last_stamp_; }

 private:
  RunRecorder& rec_;
  RunInfo& info_;
  const double stop_at_s_;
  bool started_ = false;
  double last_stamp_ = 0.0;
};

}  // namespace scenarios
