#include "cameras/calibration_file.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "world/atomic_file.h"
#include "world/input_error.h"
#include "world/yaml_reader.h"

namespace cameras {
namespace {

using world::YamlNode;

// Exact round trip for parameters; short figures for what a reader compares.
std::string exact(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
std::string figure(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}
// Not finite (a floor RMS of infinity, a log-likelihood of -inf) reads back as null too.
std::string figure_or_null(const std::optional<double>& v) { return v && std::isfinite(*v) ? figure(*v) : "null"; }
std::string exact_or_null(const std::optional<double>& v) { return v && std::isfinite(*v) ? exact(*v) : "null"; }

std::string list(std::initializer_list<double> values) {
  std::string s = "[";
  for (double v : values) s += (s.size() > 1 ? ", " : "") + exact(v);
  return s + "]";
}

// Quoted when it could be read as something else (a path with ': ').
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

void write_model(std::ostringstream& o, const CameraCalibration& c) {
  const DetectionModel& m = c.detection_model;
  o << "    detection_model:\n"
    << "      type: " << kind_name(m.kind) << "\n"
    << "      mean: " << list({m.mean.x(), m.mean.y()}) << "        # metres (gaussian)\n"
    << "      covariance: [" << list({m.covariance(0, 0), m.covariance(0, 1)}) << ", "
    << list({m.covariance(1, 0), m.covariance(1, 1)}) << "]  # m^2 (gaussian)\n"
    << "      pixel_sigma_px: " << exact(m.pixel_sigma_px) << "   # projected\n"
    << "      floor_sigma_m: " << exact(m.floor_sigma_m) << "    # projected\n"
    << "      samples: " << c.detection_samples << "\n"
    << "      heldout_log_likelihood: {gaussian: " << exact_or_null(c.heldout_gaussian)
    << ", projected: " << exact_or_null(c.heldout_projected) << "}\n";
}

void write_camera(std::ostringstream& o, const CameraCalibration& c) {
  const CameraIntrinsics& k = c.camera.intrinsics();
  const Eigen::Matrix3d& r = c.camera.pose().world_from_camera;
  const Eigen::Vector3d& p = c.camera.pose().position;
  o << "  - name: " << c.name << "\n"
    << "    method: " << c.method << "\n"
    << "    pairs: " << c.pairs << "\n"
    << "    outliers: " << c.outliers << "\n"
    << "    reprojection_rms_px: " << figure(c.reprojection_rms_px) << "\n"
    << "    floor_rms_m: " << figure_or_null(c.floor_rms_m) << "\n"
    << "    intrinsics: {width: " << k.width << ", height: " << k.height << ", fx: " << exact(k.fx)
    << ", fy: " << exact(k.fy) << ", cx: " << exact(k.cx) << ", cy: " << exact(k.cy) << ", k1: " << exact(k.k1)
    << ", k2: " << exact(k.k2) << "}\n"
    << "    pose:\n"
    << "      position: " << list({p.x(), p.y(), p.z()}) << "   # metres, world frame\n"
    << "      rotation:   # world_from_camera, rows; its columns are the camera's x, y, z axes in the world\n";
  for (int i = 0; i < 3; ++i) o << "        - " << list({r(i, 0), r(i, 1), r(i, 2)}) << "\n";
  write_model(o, c);
  if (c.comparison.empty()) return;
  o << "    comparison:\n";
  for (const auto& m : c.comparison) {
    o << "      - {method: " << m.method;
    if (!m.error.empty()) {
      o << ", error: " << quoted(m.error) << "}\n";
      continue;
    }
    o << ", reprojection_rms_px: " << figure(m.reprojection_rms_px) << ", floor_rms_m: " << figure_or_null(m.floor_rms_m)
      << ", fx: " << figure(m.fx) << ", k1: " << figure(m.k1) << ", position: [" << figure(m.position.x()) << ", "
      << figure(m.position.y()) << ", " << figure(m.position.z()) << "]}\n";
  }
}

std::optional<double> optional_double(const YamlNode& n) {
  if (n.raw().IsNull()) return std::nullopt;
  return n.as_double();
}

Eigen::Matrix3d parse_rotation(const YamlNode& n) {
  if (!n.is_sequence() || n.size() != 3) n.fail("expected 3 rows of 3 numbers (world_from_camera)");
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    const std::vector<double> row = n.at(i).as_doubles();
    if (row.size() != 3) n.at(i).fail("expected a row of 3 numbers");
    r.row(i) << row[0], row[1], row[2];
  }
  if (!(r.transpose() * r).isIdentity(1e-6) || r.determinant() < 0.0)
    n.fail("expected a rotation matrix (orthonormal, determinant +1)");
  return r;
}

CameraIntrinsics parse_intrinsics(const YamlNode& n) {
  n.expect_map();
  n.allow_only({"width", "height", "fx", "fy", "cx", "cy", "k1", "k2"});
  CameraIntrinsics k;
  k.width = n["width"].as_int();
  k.height = n["height"].as_int();
  if (k.width < 16 || k.width > 4096) n["width"].fail("expected an image size of 16..4096 pixels");
  if (k.height < 16 || k.height > 4096) n["height"].fail("expected an image size of 16..4096 pixels");
  k.fx = world::in_range(n["fx"], 1.0, 1e5);
  k.fy = world::in_range(n["fy"], 1.0, 1e5);
  k.cx = world::in_range(n["cx"], -0.5, k.width - 0.5);
  k.cy = world::in_range(n["cy"], -0.5, k.height - 0.5);
  k.k1 = world::in_range(n["k1"], -1.0, 1.0);
  k.k2 = world::in_range(n["k2"], -1.0, 1.0);
  return k;
}

DetectionModel parse_model(const YamlNode& n, CameraCalibration& c) {
  n.expect_map();
  n.allow_only({"type", "mean", "covariance", "pixel_sigma_px", "floor_sigma_m", "samples", "heldout_log_likelihood"});
  DetectionModel m;
  const auto kind = parse_kind(n["type"].as_string());
  if (!kind) n["type"].fail("expected gaussian or projected");
  m.kind = *kind;
  m.mean = n["mean"].as_vec2();
  const YamlNode cov = n["covariance"];
  if (!cov.is_sequence() || cov.size() != 2) cov.fail("expected [[xx, xy], [yx, yy]] in m^2");
  m.covariance.row(0) = cov.at(0).as_vec2().transpose();
  m.covariance.row(1) = cov.at(1).as_vec2().transpose();
  if (std::abs(m.covariance(0, 1) - m.covariance(1, 0)) > 1e-12 || !(m.covariance.determinant() > 0.0) ||
      !(m.covariance(0, 0) > 0.0))
    cov.fail("expected a symmetric positive definite covariance");
  m.pixel_sigma_px = world::non_negative(n["pixel_sigma_px"]);
  m.floor_sigma_m = world::non_negative(n["floor_sigma_m"]);
  if (m.kind == DetectionModel::Kind::kProjected && m.pixel_sigma_px == 0.0 && m.floor_sigma_m == 0.0)
    n["pixel_sigma_px"].fail("expected pixel_sigma_px or floor_sigma_m > 0 for a projected model");
  const int samples = n.get_int("samples", 0);
  if (samples < 0) n["samples"].fail("expected a count >= 0");
  c.detection_samples = static_cast<std::size_t>(samples);
  if (auto h = n.child("heldout_log_likelihood")) {
    h->allow_only({"gaussian", "projected"});
    if (auto g = h->child("gaussian")) c.heldout_gaussian = optional_double(*g);
    if (auto p = h->child("projected")) c.heldout_projected = optional_double(*p);
  }
  return m;
}

CameraCalibration parse_camera(const YamlNode& n) {
  n.expect_map();
  n.allow_only({"name", "method", "pairs", "outliers", "reprojection_rms_px", "floor_rms_m", "intrinsics", "pose",
                "detection_model", "comparison"});
  CameraCalibration c;
  c.name = n["name"].as_string();
  c.method = n["method"].as_string();
  if (c.method != "tsai" && c.method != "opencv" && c.method != "homography")
    n["method"].fail("expected tsai, opencv or homography");
  const int pairs = n["pairs"].as_int();
  if (pairs < 0) n["pairs"].fail("expected a count >= 0");
  c.pairs = static_cast<std::size_t>(pairs);
  c.outliers = static_cast<std::size_t>(std::max(0, n.get_int("outliers", 0)));
  c.reprojection_rms_px = world::non_negative(n["reprojection_rms_px"]);
  if (auto f = n.child("floor_rms_m")) c.floor_rms_m = optional_double(*f);
  const YamlNode pose = n["pose"];
  pose.expect_map();
  pose.allow_only({"position", "rotation"});
  const std::vector<double> p = pose["position"].as_doubles();
  if (p.size() != 3) pose["position"].fail("expected [x, y, z] in metres");
  CameraPose cp;
  cp.position = {p[0], p[1], p[2]};
  cp.world_from_camera = parse_rotation(pose["rotation"]);
  c.camera = PinholeCamera(parse_intrinsics(n["intrinsics"]), cp);
  c.detection_model = parse_model(n["detection_model"], c);
  if (auto cmp = n.child("comparison")) {
    // Report only: read back for tools, not used by a run.
    for (const auto& e : cmp->elements()) {
      e.allow_only({"method", "reprojection_rms_px", "floor_rms_m", "fx", "k1", "position", "error"});
      MethodReport r;
      r.method = e["method"].as_string();
      r.error = e.get_string("error", "");
      if (r.error.empty()) {
        r.reprojection_rms_px = e["reprojection_rms_px"].as_double();
        if (auto f = e.child("floor_rms_m")) r.floor_rms_m = optional_double(*f);
        r.fx = e.get_double("fx", 0.0);
        r.k1 = e.get_double("k1", 0.0);
        if (auto pos = e.child("position")) {
          const std::vector<double> v = pos->as_doubles();
          if (v.size() != 3) pos->fail("expected [x, y, z] in metres");
          r.position = {v[0], v[1], v[2]};
        }
      }
      c.comparison.push_back(r);
    }
  }
  return c;
}

}  // namespace

const CameraCalibration* CalibrationFile::find(const std::string& name) const {
  for (const auto& c : cameras)
    if (c.name == name) return &c;
  return nullptr;
}

std::string format_calibration_file(const CalibrationFile& f) {
  std::ostringstream o;
  o << "# Camera calibration written by dsmcl calibrate (format: cameras/README.md).\n"
    << "source: " << quoted(f.source) << "\n"
    << "pose_source: " << f.pose_source << "\n"
    << "marker_height: " << exact(f.marker_height) << "   # metres: the plane of the pairs\n"
    << "cameras:\n";
  for (const auto& c : f.cameras) write_camera(o, c);
  return o.str();
}

void write_calibration_file(const std::string& path, const CalibrationFile& file) {
  world::write_file_atomically(path, format_calibration_file(file));
}

CalibrationFile load_calibration_file(const std::string& path) {
  const YamlNode root = YamlNode::load_file(path);
  if (!root.is_map()) root.fail("expected a calibration mapping with a cameras: list");
  root.allow_only({"source", "pose_source", "marker_height", "cameras"});
  CalibrationFile f;
  f.source = root.get_string("source", "");
  f.pose_source = root.get_string("pose_source", "truth");
  if (f.pose_source != "truth" && f.pose_source != "estimate") root["pose_source"].fail("expected truth or estimate");
  if (auto h = root.child("marker_height")) f.marker_height = world::in_range(*h, 0.0, 10.0);
  const YamlNode list = root["cameras"];
  if (!list.is_sequence() || list.size() == 0) list.fail("expected a list of at least one camera");
  std::set<std::string> names;
  for (const auto& e : list.elements()) {
    f.cameras.push_back(parse_camera(e));
    if (!names.insert(f.cameras.back().name).second) e["name"].fail("duplicate camera '" + f.cameras.back().name + "'");
  }
  return f;
}

}  // namespace cameras
