#include "run_outputs.h"

#include <algorithm>
#include <filesystem>

#include "world/atomic_file.h"

namespace fs = std::filesystem;

namespace scenarios {

SnapshotSchedule::SnapshotSchedule(const Scenario& sc, const RunOptions& opt, double end_s) {
  times_ = sc.outputs.snapshot_times;
  times_.insert(times_.end(), opt.snapshot_times.begin(), opt.snapshot_times.end());
  if (sc.outputs.snapshot_interval_s > 0)
    for (double t = 0.0; t <= end_s + 1e-9; t += sc.outputs.snapshot_interval_s) times_.push_back(t);
  std::sort(times_.begin(), times_.end());
}

bool SnapshotSchedule::due(double rel) {
  if (next_ >= times_.size() || rel + 1e-9 < times_[next_]) return false;
  while (next_ < times_.size() && rel + 1e-9 >= times_[next_]) ++next_;
  return true;
}

FrameWriter::FrameWriter(const Scenario& sc, const RunOptions& opt)
    : on_(sc.outputs.frames || opt.write_frames), times_(opt.frame_times) {
  for (const auto& c : sc.cameras) period_s_[c.id] = 1.0 / c.rate_hz;
  if (on_) fs::create_directories(fs::path(opt.out_dir) / "frames");
}

void FrameWriter::on_frame(const world::CameraFrame& frame, double stamp, double rel, const RunRecorder& rec) const {
  if (!on_ || !wanted(frame.camera_id, rel)) return;
  world::write_image_atomically(rec.frame_path(frame.camera_id, stamp), frame.image);
}

bool FrameWriter::wanted(const std::string& camera, double rel) const {
  if (times_.empty()) return true;
  const auto period = period_s_.find(camera);
  const double next = period == period_s_.end() ? 0.0 : period->second;
  // Frame names hold 0.01 s: a frame named 12.00 may be from 11.995 s on.
  return std::any_of(times_.begin(), times_.end(),
                     [&](double t) { return rel <= t + 0.005 && t + 0.005 < rel + next; });
}

}  // namespace scenarios
