#include "run_consumers.h"

#include <algorithm>
#include <cstdio>

#include "world/atomic_file.h"

namespace scenarios {

bool RunWindow::accepts(const world::Measurement& m) const {
  if (stop_at_s_ < 0) return true;
  const double stamp = world::stamp_of(m);
  const double start = started_ ? info_.start_stamp : stamp;
  return stamp - start <= stop_at_s_ + 1e-9;
}

void RunWindow::consume(const world::Measurement& m) {
  const double stamp = world::stamp_of(m);
  if (!started_) {
    info_.start_stamp = stamp;
    rec_.set_start_stamp(stamp);
    started_ = true;
  }
  last_stamp_ = std::max(last_stamp_, stamp);
}

void LogRecording::consume(const world::Measurement& m) {
  writer_.write(m);
  clock_.lap(profile_.writing_s);
}

void FrameRecording::consume(const world::Measurement& m) {
  const auto* frame = std::get_if<world::CameraFrame>(&m);
  if (!frame) return;
  frames_.on_frame(*frame, frame->stamp, window_.rel(frame->stamp), rec_);
  clock_.lap(profile_.writing_s);
}

LocalizerFeed::LocalizerFeed(const Parts& parts, double end_s)
    : p_(parts),
      end_s_(end_s),
      fit_field_(*parts.scenario.map, 1.0),
      snapshots_(parts.scenario, parts.options, end_s),
      painter_(parts.scenario.outputs.pixels_per_metre) {}

void LocalizerFeed::consume(const world::Measurement& m) {
  if (auto* gt = std::get_if<world::GroundTruth>(&m)) {
    truth_ = gt->pose;
  } else if (auto* od = std::get_if<world::OdometryReading>(&m)) {
    for (auto& l : p_.localizers) l.on_odometry(*od);
    p_.clock.lap(p_.localizers_s);
  } else if (auto* ev = std::get_if<world::Event>(&m)) {
    p_.recorder.add_event(*ev);
  } else if (auto* scan = std::get_if<world::LaserScan>(&m)) {
    on_scan(*scan);
  }
}

void LocalizerFeed::on_scan(const world::LaserScan& scan) {
  const double stamp = scan.stamp, rel = p_.window.rel(stamp);
  ++laser_scans_;
  if (truth_) true_path_.push_back(truth_->translation());
  for (std::size_t i = 0; i < p_.localizers.size(); ++i) {
    const MetricsRow row = p_.localizers[i].on_scan(scan, stamp, rel, truth_, fit_field_);
    p_.clock.lap(p_.localizers_s);
    p_.recorder.add_row(i, row);
    p_.clock.lap(p_.profile.writing_s);
  }
  if (snapshots_.due(rel)) {
    write_snapshots(scan, stamp, rel);
    p_.clock.lap(p_.profile.writing_s);
  }
  if (p_.options.progress && rel >= next_progress_) {
    print_progress(rel);
    next_progress_ = rel + std::max(1.0, 0.05 * end_s_);
  }
  p_.clock.lap(p_.profile.bookkeeping_s);
}

void LocalizerFeed::write_snapshots(const world::LaserScan& scan, double stamp, double rel) {
  SnapshotScene scene{rel, &p_.scenario, &scan, truth_, &true_path_, p_.camera_input.recent(stamp), {}, {},
                      p_.camera_input.empty_cameras()};
  if (p_.cameras)
    for (const cameras::CameraView& v : p_.cameras->views()) scene.cameras.push_back({v.id, v.floor_polygon, v.on});
  for (const auto& v : scene.cameras)
    if (p_.cameras->learned_model(v.id)) scene.learned_cameras.insert(v.id);
  for (const auto& l : p_.localizers)
    world::write_image_atomically(p_.recorder.snapshot_path(l.name(), rel), painter_.draw(l.snapshot(scene)));
}

void LocalizerFeed::print_progress(double rel) const {
  std::fprintf(stderr, "\r  t = %6.1f / %.1f s", rel, end_s_);
  for (std::size_t i = 0; i < p_.localizers.size(); ++i) {
    const MetricsRow& last = p_.recorder.rows(i).back();
    // Without a reference pose (a bag), the scan's fit to the map instead of the error.
    if (truth_)
      std::fprintf(stderr, "   %s: %.2f m, %zu particles", p_.localizers[i].name().c_str(), last.error_m,
                   p_.localizers[i].filter().size());
    else
      std::fprintf(stderr, "   %s: %.0f%% of beams fit, %zu particles", p_.localizers[i].name().c_str(),
                   100.0 * last.beams_within_10cm, p_.localizers[i].filter().size());
  }
  std::fflush(stderr);
}

}  // namespace scenarios
