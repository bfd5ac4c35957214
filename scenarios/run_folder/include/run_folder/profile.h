#pragma once
// Where a run's wall time went (issue 17: `dsmcl run --profile`). Every
// second of the run is charged to exactly one stage, so the stages add up to
// the run's wall time (setup included). Wall-clock figures: timing.json's
// "profile", and summary.json's only when asked for (dsmcl run --profile).

#include <string>
#include <vector>

namespace run_folder {

struct LocalizerProfile {
  std::string name;
  double setup_s = 0.0;   // one-time work: models built at construction, the beam model's ray table
  double update_s = 0.0;  // filter updates (laser: motion, sensor, resampling) and camera updates
};

struct RunProfile {
  // Before the first measurement (simulator, camera detector training,
  // localizers' maps) and the localizers' one-time work inside the run.
  double setup_s = 0.0;
  double simulation_s = 0.0;   // the source's next measurement (physics, laser, a log's parsing), without rendering
  double rendering_s = 0.0;    // camera frames (OSMesa)
  double detection_s = 0.0;    // marker detection in the frames
  std::vector<LocalizerProfile> localizers;
  double bookkeeping_s = 0.0;  // estimates, metrics rows, the run loop itself
  double writing_s = 0.0;      // run folder files: metrics, snapshots, frames, a recorded log
  double total_s = 0.0;        // wall seconds, setup included: the sum of the above
};

}  // namespace run_folder
