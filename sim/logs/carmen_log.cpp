#include "sim/logs/carmen_log.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "carmen_records.h"
#include "world/input_error.h"
#include "world/input_file.h"

namespace sim {
namespace {

using logs_detail::CarmenRecord;

// Two poses written from the same numbers (the corrected layout repeats
// them verbatim; 1e-6 allows for a writer printing fewer digits).
bool same_pose(const world::Pose2& a, const world::Pose2& b) {
  return std::abs(a.x - b.x) < 1e-6 && std::abs(a.y - b.y) < 1e-6 &&
         std::abs(world::angle_difference(a.theta, b.theta)) < 1e-6;
}

// Auto-detection (CarmenLogOptions::corrected_log): the first scans all show
// the corrected layout's signature, x y theta == odom pose, then a reset ODOM
// equal to it on the next record.
bool looks_corrected(const std::vector<CarmenRecord>& records) {
  int checked = 0;
  for (std::size_t i = 0; i < records.size() && checked < 20; ++i) {
    const CarmenRecord& r = records[i];
    if (r.kind != CarmenRecord::Kind::kFrontLaser) continue;
    if (!same_pose(r.pose, r.odom_pose)) return false;
    if (i + 1 >= records.size()) break;  // last record: nothing to check against
    const CarmenRecord& after = records[i + 1];
    if (after.kind != CarmenRecord::Kind::kOdometry || !same_pose(after.pose, r.pose)) return false;
    ++checked;
  }
  return checked > 0;
}

constexpr double kMaxScanStepBackS = 10.0;
constexpr std::size_t kMaxScansAtOneStamp = 10;

std::string read_whole_file(const std::string& path) {
  return world::read_input_file(path, "a CARMEN log file");
}

// Corrected layout: the first ODOM after each FLASER is a reset, carrying
// no motion and a junk stamp; it is consumed and never emitted.
std::vector<bool> odometry_resets(const std::vector<CarmenRecord>& records) {
  std::vector<bool> is_reset(records.size(), false);
  for (std::size_t i = 0; i + 1 < records.size(); ++i) {
    if (records[i].kind != CarmenRecord::Kind::kFrontLaser) continue;
    for (std::size_t j = i + 1; j < records.size(); ++j) {
      if (records[j].kind == CarmenRecord::Kind::kFrontLaser) break;  // no ODOM before the next scan
      if (records[j].kind == CarmenRecord::Kind::kOdometry) {
        is_reset[j] = true;
        break;
      }
    }
  }
  return is_reset;
}

}  // namespace

std::size_t make_stamps_non_decreasing(std::vector<double>& stamps, const std::vector<bool>& is_scan,
                                       std::size_t* scans_changed) {
  const std::size_t n = stamps.size();
  std::size_t changed = 0, scan_changes = 0;
  // Scans first: they are the anchors, raised only where scans themselves go back.
  double last_scan = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_scan[i]) continue;
    if (stamps[i] < last_scan) {
      stamps[i] = last_scan;
      ++scan_changes;
    }
    last_scan = stamps[i];
  }
  // Then the rest, between the previous stamp and the next scan's.
  std::vector<double> next_scan(n, std::numeric_limits<double>::infinity());
  double upcoming = std::numeric_limits<double>::infinity();
  for (std::size_t i = n; i-- > 0;) {
    next_scan[i] = upcoming;
    if (is_scan[i]) upcoming = stamps[i];
  }
  double running = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_scan[i]) {
      const double s = std::min(std::max(stamps[i], running), next_scan[i]);
      if (s != stamps[i]) ++changed;
      stamps[i] = s;
    }
    running = stamps[i];
  }
  if (scans_changed) *scans_changed = scan_changes;
  return changed + scan_changes;
}

CarmenLogPlayer::CarmenLogPlayer(const std::string& path, const CarmenLogOptions& options) : path_(path) {
  if (!(options.range_max > 0.0) || !(options.range_min >= 0.0) || options.range_min >= options.range_max)
    throw world::InputError(path, 0, "range_max", "expected 0 <= range_min < range_max");
  // 1. Lines to records.
  logs_detail::CarmenParse parse = logs_detail::parse_carmen_text(read_whole_file(path), path, options);
  stats_ = parse.stats;
  problems_ = std::move(parse.problems);
  std::vector<CarmenRecord>& records = parse.records;
  if (records.empty())
    throw world::InputError(path, 0, "",
                            "expected a CARMEN log, found no measurement records" +
                                (problems_.empty() ? std::string()
                                                   : " (" + std::to_string(problems_.size()) +
                                                         " corrupt lines skipped, the first: " + problems_.front() + ")"));
  // 2. The layout, and the stamp rule over everything emitted.
  const bool corrected = options.corrected_log == CorrectedLogLayout::kYes ||
                         (options.corrected_log == CorrectedLogLayout::kAuto && looks_corrected(records));
  stats_.corrected_layout = corrected;
  const std::vector<bool> is_reset = corrected ? odometry_resets(records) : std::vector<bool>(records.size(), false);
  // The stamp rule absorbs jitter (the Intel log's scans step back by up to
  // 0.86 s); a clock that runs backwards for longer would freeze the stream
  // at one stamp for that long: refused, at the line where it went back. So
  // is a clock that stopped (more than kMaxScansAtOneStamp scans in a row at
  // one stamp; the Intel log has at most 1), which freezes it the same way.
  double latest_scan = -std::numeric_limits<double>::infinity();
  int latest_line = 0;
  std::size_t scans_at_latest = 0;
  for (const CarmenRecord& r : records) {
    if (!r.is_laser()) continue;
    if (r.stamp < latest_scan - kMaxScanStepBackS) {
      char what[200];
      std::snprintf(what, sizeof what,
                    "expected scan stamps in time order, the clock goes back %.1f s from line %d (at most %.0f s "
                    "back is absorbed)",
                    latest_scan - r.stamp, latest_line, kMaxScanStepBackS);
      throw world::InputError(path, r.line, "", what);
    }
    if (r.stamp == latest_scan && ++scans_at_latest > kMaxScansAtOneStamp) {
      char what[200];
      std::snprintf(what, sizeof what,
                    "expected scan stamps that advance, the clock stops at %.3f s from line %d (at most %zu scans in "
                    "a row share a stamp)",
                    r.stamp, latest_line, kMaxScansAtOneStamp);
      throw world::InputError(path, r.line, "", what);
    }
    if (r.stamp > latest_scan) latest_scan = r.stamp, latest_line = r.line, scans_at_latest = 1;
  }
  std::vector<double> stamps;
  std::vector<bool> is_scan;
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (is_reset[i]) continue;
    stamps.push_back(records[i].stamp);
    is_scan.push_back(records[i].is_laser());
  }
  stats_.stamps_adjusted = make_stamps_non_decreasing(stamps, is_scan, &stats_.scan_stamps_adjusted);
  // 3. Records to measurements.
  std::vector<PixelDetection> camera_lines;
  emit(records, is_reset, stamps, corrected, camera_lines);
  // 4. Odometry that lies, when asked for (over the span of the other measurements).
  const OdometryFaultInjector faults = apply_odometry_faults(stream_, options.odometry_faults, options.odometry_faults_seed);
  stats_.odometry_faulty = faults.readings_changed();
  stats_.odometry_dropped = faults.readings_dropped();
  // 5. What the cameras saw, into the one stream.
  merge_camera_lines(std::move(camera_lines));
}

void CarmenLogPlayer::merge_camera_lines(std::vector<PixelDetection> lines) {
  if (lines.empty()) return;
  std::stable_sort(lines.begin(), lines.end(),
                   [](const PixelDetection& a, const PixelDetection& b) { return a.stamp < b.stamp; });
  std::vector<world::Measurement> merged;
  merged.reserve(stream_.size() + lines.size());
  std::size_t next = 0;
  for (auto& m : stream_) {
    const double t = world::stamp_of(m);
    for (; next < lines.size() && lines[next].stamp < t; ++next) merged.push_back(to_observation(lines[next]));
    merged.push_back(std::move(m));
  }
  for (; next < lines.size(); ++next) merged.push_back(to_observation(lines[next]));
  stream_ = std::move(merged);
}

// Raw odometry, rebuilt from the corrected layout (README "What the poses
// mean"): compose p^-1 q for consecutive non-reset ODOM poses; resets only
// move p. `stamps` holds one stamp per record that is not a reset.
void CarmenLogPlayer::emit(std::vector<logs_detail::CarmenRecord>& records, const std::vector<bool>& is_reset,
                           const std::vector<double>& stamps, bool corrected,
                           std::vector<PixelDetection>& camera_lines) {
  std::optional<world::Pose2> previous_odom;
  world::Pose2 rebuilt;
  for (std::size_t i = 0, k = 0; i < records.size(); ++i) {
    CarmenRecord& r = records[i];
    if (is_reset[i]) {
      previous_odom = r.pose;
      ++stats_.odometry_resets;
      continue;
    }
    const double stamp = stamps[k++];
    switch (r.kind) {
      case CarmenRecord::Kind::kOdometry:
        if (corrected) {
          rebuilt = previous_odom ? rebuilt.compose(previous_odom->between(r.pose)) : r.pose;
          previous_odom = r.pose;
          stream_.push_back(world::OdometryReading{stamp, rebuilt});
        } else {
          stream_.push_back(world::OdometryReading{stamp, r.pose});
        }
        break;
      case CarmenRecord::Kind::kFrontLaser:
      case CarmenRecord::Kind::kRearLaser:
        if (corrected && r.kind == CarmenRecord::Kind::kFrontLaser) {
          stream_.push_back(world::GroundTruth{stamp, r.pose});
        } else if (!corrected) {
          // odom_x odom_y odom_theta: the robot's odometry at the scan.
          stream_.push_back(world::OdometryReading{stamp, r.odom_pose});
        }
        r.scan.stamp = stamp;
        stream_.push_back(std::move(r.scan));
        break;
      case CarmenRecord::Kind::kRobotLaser:
        if (!corrected) stream_.push_back(world::OdometryReading{stamp, r.odom_pose});
        r.scan.stamp = stamp;
        stream_.push_back(std::move(r.scan));
        break;
      case CarmenRecord::Kind::kTruePose:
        stream_.push_back(world::GroundTruth{stamp, r.pose});
        break;
      case CarmenRecord::Kind::kCamera:
        r.detection.stamp = stamp;
        camera_lines.push_back(std::move(r.detection));
        break;
    }
  }
}

std::optional<world::Measurement> CarmenLogPlayer::next() {
  if (cursor_ >= stream_.size()) return std::nullopt;
  return stream_[cursor_++];
}

std::string CarmenLogPlayer::description() const {
  return "carmen: " + std::filesystem::path(path_).filename().string() +
         (stats_.corrected_layout ? " (corrected layout)" : "");
}

namespace {

template <typename Enum>
Enum parse_choice(const world::YamlNode& node, std::initializer_list<std::pair<const char*, Enum>> choices) {
  const std::string value = node.as_string();
  std::string names;
  for (const auto& [name, e] : choices) {
    if (value == name) return e;
    names += (names.empty() ? "" : " | ") + std::string(name);
  }
  node.fail("expected one of " + names);
}

}  // namespace

CarmenLogOptions load_carmen_log_options(const world::YamlNode& node) {
  node.expect_map();
  node.allow_only({"beam_angles", "range_max", "range_min", "corrected_log", "corrupt_lines", "odometry_faults"});
  CarmenLogOptions o;
  if (auto n = node.child("beam_angles"))
    o.beam_angles = parse_choice<CarmenBeamAngles>(
        *n, {{"from_minus_90", CarmenBeamAngles::kFromMinus90}, {"centered", CarmenBeamAngles::kCentered}});
  if (auto n = node.child("range_max")) o.range_max = world::positive(*n);
  if (auto n = node.child("range_min")) o.range_min = world::non_negative(*n);
  if (o.range_min >= o.range_max) node["range_min"].fail("expected range_min < range_max");
  if (auto n = node.child("corrected_log"))
    o.corrected_log = parse_choice<CorrectedLogLayout>(
        *n, {{"auto", CorrectedLogLayout::kAuto}, {"yes", CorrectedLogLayout::kYes}, {"no", CorrectedLogLayout::kNo}});
  if (auto n = node.child("corrupt_lines"))
    o.corrupt_lines =
        parse_choice<CorruptLinePolicy>(*n, {{"skip", CorruptLinePolicy::kSkip}, {"fatal", CorruptLinePolicy::kFatal}});
  if (auto n = node.child("odometry_faults")) o.odometry_faults = parse_odometry_faults(*n);
  return o;
}

}  // namespace sim
