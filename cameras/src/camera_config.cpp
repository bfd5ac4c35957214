#include "cameras/camera_config.h"

#include <cctype>
#include <cmath>
#include <set>

#include "cameras/visibility.h"
#include "world/input_error.h"

namespace cameras {
namespace {

using world::YamlNode;

constexpr double kDegrees = M_PI / 180.0;

Eigen::Vector3d parse_point3(const YamlNode& n) {
  const std::vector<double> v = n.is_sequence() && n.size() == 3 ? n.as_doubles() : std::vector<double>{};
  if (v.size() != 3) n.fail("expected a point [x, y, z] in metres");
  return {v[0], v[1], v[2]};
}

bool valid_id(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  return true;
}

cameras::CameraPose parse_pose(const YamlNode& n) {
  const Eigen::Vector3d position = parse_point3(n["position"]);
  const bool angles = n.has("yaw_deg") || n.has("pitch_deg") || n.has("roll_deg");
  if (auto t = n.child("look_at")) {
    if (angles) n.fail("expected either look_at or yaw_deg/pitch_deg/roll_deg, not both");
    const Eigen::Vector3d target = parse_point3(*t);
    if ((target - position).norm() < 1e-6) t->fail("expected a point other than the camera's position");
    return cameras::CameraPose::look_at(position, target);
  }
  if (!angles) n.fail("expected look_at: [x, y, z] or yaw_deg and pitch_deg");
  const double yaw = world::in_range(n["yaw_deg"], -360.0, 360.0) * kDegrees;
  const double pitch = world::in_range(n["pitch_deg"], -90.0, 90.0) * kDegrees;
  const double roll = n.has("roll_deg") ? world::in_range(n["roll_deg"], -180.0, 180.0) * kDegrees : 0.0;
  return cameras::CameraPose::from_yaw_pitch_roll(position, yaw, pitch, roll);
}

cameras::CameraIntrinsics parse_intrinsics(const YamlNode& n) {
  auto size = [&](const char* key, int fallback) {
    if (!n.has(key)) return fallback;
    const int v = n[key].as_int();
    if (v < 16 || v > 4096) n[key].fail("expected an image size of 16..4096 pixels");
    return v;
  };
  const int width = size("width", 640), height = size("height", 480);
  const bool focal = n.has("fx") || n.has("fy") || n.has("cx") || n.has("cy");
  cameras::CameraIntrinsics k;
  if (focal) {
    if (n.has("hfov_deg")) n["hfov_deg"].fail("expected either hfov_deg or fx/fy/cx/cy, not both");
    k.width = width, k.height = height;
    k.fx = world::in_range(n["fx"], 1.0, 1e5);
    k.fy = world::in_range(n["fy"], 1.0, 1e5);
    k.cx = n.has("cx") ? world::in_range(n["cx"], -0.5, width - 0.5) : 0.5 * (width - 1);
    k.cy = n.has("cy") ? world::in_range(n["cy"], -0.5, height - 0.5) : 0.5 * (height - 1);
  } else {
    const double hfov = n.has("hfov_deg") ? world::in_range(n["hfov_deg"], 1.0, 170.0) : 90.0;
    k = cameras::CameraIntrinsics::from_hfov(width, height, hfov * kDegrees);
  }
  // Real lenses stay well inside these; beyond them undistort() stops converging.
  if (auto v = n.child("k1")) k.k1 = world::in_range(*v, -1.0, 1.0);
  if (auto v = n.child("k2")) k.k2 = world::in_range(*v, -1.0, 1.0);
  return k;
}

// The keys a fixed and a mounted camera share, read the same way.
CameraConfig parse_camera_keys(const YamlNode& n, double physics_hz) {
  CameraConfig c;
  const YamlNode id = n["id"];
  c.id = id.as_string();
  if (!valid_id(c.id)) id.fail("expected an id of letters, digits, '_' or '-'");
  c.pose = parse_pose(n);
  c.intrinsics = parse_intrinsics(n);
  if (auto v = n.child("rate")) c.rate_hz = world::in_range(*v, 1e-3, physics_hz);
  if (auto v = n.child("latency")) c.latency_s = world::in_range(*v, 0.0, 10.0);
  if (auto v = n.child("pixel_noise")) c.pixel_noise_px = world::in_range(*v, 0.0, 50.0);
  if (auto v = n.child("image_noise")) c.image_noise = world::in_range(*v, 0.0, 50.0);
  c.enabled = n.get_bool("enabled", true);
  return c;
}

CameraConfig parse_camera(const YamlNode& n, const world::WorldGeometry& world, double physics_hz) {
  n.expect_map();
  n.allow_only({"id", "position", "look_at", "yaw_deg", "pitch_deg", "roll_deg", "width", "height", "hfov_deg", "fx",
                "fy", "cx", "cy", "k1", "k2", "rate", "latency", "detector", "pixel_noise", "image_noise", "enabled",
                "calibration", "miss_rate"});
  CameraConfig c = parse_camera_keys(n, physics_hz);
  const std::string detector = n.get_string("detector", "rendered");
  if (detector == "rendered") c.detector = CameraConfig::Detector::kRendered;
  else if (detector == "analytic") c.detector = CameraConfig::Detector::kAnalytic;
  else n["detector"].fail("expected rendered or analytic");
  // 0 is accepted, so a sweep can switch a camera to analytic with two --set overrides.
  if (c.image_noise > 0.0 && c.detector != CameraConfig::Detector::kRendered)
    n["image_noise"].fail("image_noise goes with detector: rendered (analytic cameras have no pixels; set it to 0)");
  if (auto v = n.child("miss_rate")) {
    c.miss_rate = world::in_range(*v, 0.0, 0.99);
    if (c.miss_rate > 0.0 && c.detector != CameraConfig::Detector::kAnalytic)
      v->fail("miss_rate goes with detector: analytic (a rendered camera misses what its detector misses)");
  }
  if (auto v = n.child("calibration")) {
    const std::string value = v->as_string();
    if (value.empty()) v->fail("expected truth, online or a calibration file from dsmcl calibrate");
    if (value == "online") c.calibration_online = true;
    else if (value != "truth") c.calibration_file = v->resolve_path(value);
  }
  // Coarse grid: only "some floor or none" matters here.
  cameras::VisibleFloorParams floor;
  floor.resolution = 0.1;
  if (cameras::visible_floor_region(c.camera(), world, floor).empty())
    n.fail("camera '" + c.id + "' sees no floor of the world (check position, look_at or angles)");
  return c;
}

}  // namespace

CameraPose mounted_pose(const CameraPose& p, const world::Pose2& robot) {
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(robot.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  CameraPose out;
  out.position = Eigen::Vector3d(robot.x, robot.y, 0.0) + turn * p.position;
  out.world_from_camera = turn * p.world_from_camera;
  return out;
}

std::vector<CameraConfig> parse_mounted_camera_configs(const YamlNode& list, std::size_t robot, double physics_hz) {
  list.expect_sequence();
  std::vector<CameraConfig> out;
  for (const auto& n : list.elements()) {
    n.expect_map();
    n.allow_only({"id", "position", "look_at", "yaw_deg", "pitch_deg", "roll_deg", "width", "height", "hfov_deg",
                  "fx", "fy", "cx", "cy", "k1", "k2", "rate", "latency", "pixel_noise", "image_noise", "enabled"});
    CameraConfig c = parse_camera_keys(n, physics_hz);
    c.mounted_on = robot;
    // Some pixel must meet the floor in front of the robot, within 20 m.
    const PinholeCamera cam = c.camera();
    bool floor = false;
    for (int u = 0; u < 5 && !floor; ++u)
      for (int v = 0; v < 5 && !floor; ++v) {
        const Eigen::Vector2d px((u + 0.5) / 5.0 * c.intrinsics.width - 0.5,
                                 (v + 0.5) / 5.0 * c.intrinsics.height - 0.5);
        const auto p = cam.back_project_to_plane(px, 0.0);
        floor = p && p->head<2>().norm() < 20.0;
      }
    if (!floor)
      n.fail("camera '" + c.id + "' sees no floor within 20 m of its robot (check position, look_at or angles)");
    for (const auto& other : out)
      if (other.id == c.id) n["id"].fail("duplicate camera id '" + c.id + "'");
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<CameraConfig> parse_camera_configs(const YamlNode& list, const world::WorldGeometry& world,
                                               double physics_hz) {
  list.expect_sequence();
  std::vector<CameraConfig> out;
  std::set<std::string> ids;
  for (const auto& e : list.elements()) {
    out.push_back(parse_camera(e, world, physics_hz));
    if (!ids.insert(out.back().id).second) e["id"].fail("duplicate camera id '" + out.back().id + "'");
  }
  return out;
}

void check_camera_events(const YamlNode& scenario_root, const std::vector<CameraConfig>& cameras) {
  const auto events = scenario_root.child("events");
  if (!events) return;
  std::set<std::string> ids;
  std::string known;
  for (const auto& c : cameras) {
    ids.insert(c.id);
    known += (known.empty() ? "" : ", ") + c.id;
  }
  for (const auto& e : events->elements()) {
    const auto camera = e.child("camera");
    if (!camera) continue;
    const std::string id = camera->as_string();
    if (ids.count(id) == 0)
      camera->fail("expected the id of a camera in cameras (" + (known.empty() ? std::string("none") : known) +
                   "), got '" + id + "'");
  }
}

}  // namespace cameras
