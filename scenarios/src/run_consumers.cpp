#include "run_consumers.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/core/utility.hpp>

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
      painter_(parts.scenario.outputs.pixels_per_metre),
      batch_(parts.scenario.team()),
      last_scans_(parts.scenario.robots.size()),
      truths_(parts.scenario.robots.size()),
      true_paths_(parts.scenario.robots.size()) {}

void LocalizerFeed::consume(const world::Measurement& m) {
  if (auto* gt = std::get_if<world::GroundTruth>(&m)) {
    truths_.at(gt->robot) = gt->pose;
  } else if (auto* od = std::get_if<world::OdometryReading>(&m)) {
    for (auto& l : p_.localizers)
      if (l.robot() == od->robot) l.on_odometry(*od);
    p_.clock.lap(p_.localizers_s);
  } else if (auto* ev = std::get_if<world::Event>(&m)) {
    p_.recorder.add_event(*ev);
  } else if (auto* scan = std::get_if<world::LaserScan>(&m)) {
    if (batch_) held_.push_back({*scan, truths_.at(scan->robot)});
    else on_scan(*scan);
  }
}

void LocalizerFeed::update_held_scans(const world::Measurement* m) {
  if (held_.empty()) return;
  if (m && world::stamp_of(*m) == held_.front().scan.stamp &&
      (std::holds_alternative<world::OdometryReading>(*m) || std::holds_alternative<world::GroundTruth>(*m) ||
       std::holds_alternative<world::LaserScan>(*m)))
    return;  // the same stamp's next robot: held on
  std::vector<HeldScan> scans;
  scans.swap(held_);
  update_scans(scans);
}

void LocalizerFeed::on_scan(const world::LaserScan& scan) { update_scans({{scan, truths_.at(scan.robot)}}); }

void LocalizerFeed::update_scans(const std::vector<HeldScan>& scans) {
  // Each scan's localizers, in the localizers' order (rows as a serial run writes them).
  std::vector<std::pair<std::size_t, const HeldScan*>> jobs;
  for (const HeldScan& h : scans) {
    ++laser_scans_;
    if (h.truth) true_paths_.at(h.scan.robot).push_back(h.truth->translation());
    last_scans_.at(h.scan.robot) = h.scan;
    for (std::size_t i = 0; i < p_.localizers.size(); ++i)
      if (p_.localizers[i].robot() == h.scan.robot) jobs.emplace_back(i, &h);
  }
  const double stamp = scans.back().scan.stamp, rel = p_.window.rel(stamp);
  std::vector<MetricsRow> rows(jobs.size());
  const auto update = [&](std::size_t j) {
    const HeldScan& h = *jobs[j].second;
    rows[j] = p_.localizers[jobs[j].first].on_scan(h.scan, h.scan.stamp, p_.window.rel(h.scan.stamp), h.truth,
                                                   fit_field_);
  };
  if (batch_ && jobs.size() > 1) {
    // cv::parallel_for_ (OpenCV, linked already; decisions/0041): each
    // localizer is its own filter with its own engine, so any order gives the same bits.
    cv::parallel_for_(cv::Range(0, static_cast<int>(jobs.size())), [&](const cv::Range& r) {
      for (int j = r.start; j < r.end; ++j) update(static_cast<std::size_t>(j));
    });
    p_.clock.lap(p_.localizers_s);
    for (std::size_t j = 0; j < jobs.size(); ++j) p_.recorder.add_row(jobs[j].first, rows[j]);
    p_.clock.lap(p_.profile.writing_s);
  } else {
    // One at a time, each row on disk as soon as its update is done (a run
    // killed during a slow update keeps the rows before it).
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      update(j);
      p_.clock.lap(p_.localizers_s);
      p_.recorder.add_row(jobs[j].first, rows[j]);
      p_.clock.lap(p_.profile.writing_s);
    }
  }
  // Snapshots and progress after the team's last robot has scanned.
  const world::LaserScan& scan = scans.back().scan;
  if (scan.robot + 1 < truths_.size()) return;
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
  SnapshotScene scene{rel, &p_.scenario, &scan, truths_.front(), &true_paths_.front(), p_.camera_input.recent(stamp),
                      {}, {}, p_.camera_input.empty_cameras()};
  if (p_.cameras)
    for (const cameras::CameraView& v : p_.cameras->views()) scene.cameras.push_back({v.id, v.floor_polygon, v.on});
  for (const auto& v : scene.cameras)
    if (p_.cameras->learned_model(v.id)) scene.learned_cameras.insert(v.id);
  for (const auto& l : p_.localizers) {
    // Each robot's picture with its own truth, path and scan (a lone robot's: the one).
    scene.truth = truths_.at(l.robot());
    scene.true_path = &true_paths_.at(l.robot());
    if (p_.scenario.team()) scene.scan = &last_scans_.at(l.robot());
    SnapshotInput in = l.snapshot(scene);
    if (p_.scenario.team()) add_team_layers(in, l, stamp);
    world::write_image_atomically(p_.recorder.snapshot_path(l.key(), rel), painter_.draw(in));
  }
}

namespace {

cv::Scalar bgr(const world::Color& c) {
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};
}

// A mounted camera's horizontal field of view from its robot at `robot`, 6 m deep.
std::vector<Eigen::Vector2d> camera_wedge(const cameras::CameraConfig& c, const world::Pose2& robot) {
  const cameras::PinholeCamera camera(c.intrinsics, cameras::mounted_pose(c.pose, robot));
  const double mid = 0.5 * (c.intrinsics.height - 1);
  const Eigen::Vector2d apex = camera.pose().position.head<2>();
  std::vector<Eigen::Vector2d> wedge{apex};
  for (const double u : {-0.5, c.intrinsics.width - 0.5}) {
    const Eigen::Vector3d ray = camera.pixel_ray({u, mid});
    const Eigen::Vector2d flat =
        ray.head<2>().norm() > 1e-9 ? Eigen::Vector2d(ray.head<2>().normalized()) : Eigen::Vector2d::Zero();
    wedge.push_back(apex + 6.0 * flat);
  }
  return wedge;
}

}  // namespace

void LocalizerFeed::add_team_layers(SnapshotInput& in, const LocalizerRun& l, double stamp) const {
  const Scenario& sc = p_.scenario;
  const auto wedges_of = [&](std::size_t robot) {
    std::vector<std::vector<Eigen::Vector2d>> out;
    if (truths_.at(robot))
      for (const auto& c : sc.robots.at(robot).cameras) out.push_back(camera_wedge(c, *truths_.at(robot)));
    return out;
  };
  in.particle_color = bgr(sc.sim.robots.at(l.robot()).robot.description.marker.front_color);
  in.camera_wedges = wedges_of(l.robot());
  for (const LocalizerRun& other : p_.localizers) {
    if (other.robot() == l.robot() || other.name() != l.name()) continue;
    TeammateLayer t;
    t.id = sc.robots.at(other.robot()).id;
    t.color = bgr(sc.sim.robots.at(other.robot()).robot.description.marker.front_color);
    const auto& xs = other.filter().xs();
    const auto& ys = other.filter().ys();
    const std::size_t step = std::max<std::size_t>(1, xs.size() / 2000);  // enough to show its shape
    for (std::size_t k = 0; k < xs.size(); k += step) t.particles.emplace_back(xs[k], ys[k]);
    t.truth = truths_.at(other.robot());
    t.camera_wedges = wedges_of(other.robot());
    in.teammates.push_back(std::move(t));
  }
  if (p_.team)
    for (const cameras::RobotSighting& s : p_.team->recent(stamp))
      if (truths_.at(s.detector) && truths_.at(s.detected))
        in.sightings.emplace_back(truths_.at(s.detector)->translation(), truths_.at(s.detected)->translation());
}

void LocalizerFeed::print_progress(double rel) const {
  std::fprintf(stderr, "\r  t = %6.1f / %.1f s", rel, end_s_);
  for (std::size_t i = 0; i < p_.localizers.size(); ++i) {
    if (p_.recorder.rows(i).empty()) continue;
    const MetricsRow& last = p_.recorder.rows(i).back();
    // Without a reference pose (a bag), the scan's fit to the map instead of the error.
    if (truths_.at(p_.localizers[i].robot()))
      std::fprintf(stderr, "   %s: %.2f m, %zu particles", p_.localizers[i].key().c_str(), last.error_m,
                   p_.localizers[i].filter().size());
    else
      std::fprintf(stderr, "   %s: %.0f%% of beams fit, %zu particles", p_.localizers[i].key().c_str(),
                   100.0 * last.beams_within_10cm, p_.localizers[i].filter().size());
  }
  std::fflush(stderr);
}

}  // namespace scenarios
