#include "cameras/calibration_file.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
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

std::string exact_or_null(double v) { return std::isfinite(v) ? exact(v) : "null"; }
std::string flag(bool b) { return b ? "true" : "false"; }

void write_refinement(std::ostringstream& o, const CameraCalibration& c) {
  if (c.lens_model)
    o << "    lens_model: {k2: " << flag(c.lens_model->k2)
      << ", principal_point: " << (c.lens_model->principal_point ? "free" : "centre") << "}\n";
  if (c.heldout_rms_px) o << "    heldout_rms_px: " << figure_or_null(c.heldout_rms_px) << "\n";
  if (c.model_selection) {
    const ModelSelection& m = *c.model_selection;
    o << "    model_selection:   # held-out RMS of each lens model over the folds; the chosen one is written\n"
      << "      folds: " << m.folds << "\n"
      << "      chosen: " << m.chosen << "   # index into candidates\n"
      << "      reason: " << quoted(m.reason) << "\n"
      << "      candidates:\n";
    for (const auto& k : m.candidates)
      o << "        - {k2: " << flag(k.model.k2) << ", principal_point: " << (k.model.principal_point ? "free" : "centre")
        << ", heldout_rms_px: " << figure_or_null(k.heldout_rms_px) << "}\n";
  }
  if (c.standard_deviations) {
    const CalibrationSigmas& d = *c.standard_deviations;
    o << "    standard_deviations:   # one sigma (0: held; null: not known), from the covariance scaled by the pixel noise\n"
      << "      model: " << quoted(d.model) << "   # the lens model they are of\n"
      << "      intrinsics: {fx: " << exact_or_null(d.fx) << ", fy: " << exact_or_null(d.fy) << ", cx: " << exact_or_null(d.cx)
      << ", cy: " << exact_or_null(d.cy) << ", k1: " << exact_or_null(d.k1) << ", k2: " << exact_or_null(d.k2) << "}\n"
      << "      position: [" << exact_or_null(d.position.x()) << ", " << exact_or_null(d.position.y()) << ", "
      << exact_or_null(d.position.z()) << "]   # metres, world axes\n"
      << "      rotation_rad: [" << exact_or_null(d.rotation.x()) << ", " << exact_or_null(d.rotation.y()) << ", "
      << exact_or_null(d.rotation.z()) << "]   # about the camera's x, y, z axes\n"
      << "      pixel_noise_px: " << exact_or_null(d.pixel_noise_px) << "\n";
  }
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
  write_refinement(o, c);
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
      << figure(m.position.y()) << ", " << figure(m.position.z()) << "]";
    if (m.cx) o << ", cx: " << figure(*m.cx);
    if (m.cy) o << ", cy: " << figure(*m.cy);
    if (m.k2) o << ", k2: " << figure(*m.k2);
    if (m.heldout_rms_px) o << ", heldout_rms_px: " << figure_or_null(m.heldout_rms_px);
    o << "}\n";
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

// A candidate of model_selection also holds its heldout_rms_px.
LensModel parse_lens_model(const YamlNode& n, bool candidate) {
  n.expect_map();
  if (candidate) n.allow_only({"k2", "principal_point", "heldout_rms_px"});
  else n.allow_only({"k2", "principal_point"});
  LensModel m;
  m.k2 = n["k2"].as_bool();
  const std::string pp = n["principal_point"].as_string();
  if (pp != "free" && pp != "centre") n["principal_point"].fail("expected free or centre");
  m.principal_point = pp == "free";
  return m;
}

// null reads back as NaN (not known), as written.
double sigma(const YamlNode& n) {
  if (n.raw().IsNull()) return std::numeric_limits<double>::quiet_NaN();
  return world::non_negative(n);
}

Eigen::Vector3d sigma3(const YamlNode& n) {
  if (!n.is_sequence() || n.size() != 3) n.fail("expected [x, y, z] standard deviations");
  return {sigma(n.at(0)), sigma(n.at(1)), sigma(n.at(2))};
}

CalibrationSigmas parse_sigmas(const YamlNode& n) {
  n.expect_map();
  n.allow_only({"model", "intrinsics", "position", "rotation_rad", "pixel_noise_px"});
  CalibrationSigmas d;
  d.model = n.get_string("model", "");
  const YamlNode k = n["intrinsics"];
  k.expect_map();
  k.allow_only({"fx", "fy", "cx", "cy", "k1", "k2"});
  d.fx = sigma(k["fx"]);
  d.fy = sigma(k["fy"]);
  d.cx = sigma(k["cx"]);
  d.cy = sigma(k["cy"]);
  d.k1 = sigma(k["k1"]);
  d.k2 = sigma(k["k2"]);
  d.position = sigma3(n["position"]);
  d.rotation = sigma3(n["rotation_rad"]);
  d.pixel_noise_px = sigma(n["pixel_noise_px"]);
  return d;
}

ModelSelection parse_selection(const YamlNode& n) {
  n.expect_map();
  n.allow_only({"folds", "chosen", "reason", "candidates"});
  ModelSelection m;
  const int folds = n["folds"].as_int();
  if (folds < 2) n["folds"].fail("expected at least 2 folds");
  m.folds = static_cast<std::size_t>(folds);
  m.reason = n.get_string("reason", "");
  const YamlNode list = n["candidates"];
  if (!list.is_sequence() || list.size() == 0) list.fail("expected a list of lens models");
  for (const auto& e : list.elements()) m.candidates.push_back({parse_lens_model(e, true), e["heldout_rms_px"].as_double()});
  const int chosen = n["chosen"].as_int();
  if (chosen < 0 || chosen >= static_cast<int>(m.candidates.size())) n["chosen"].fail("expected an index into candidates");
  m.chosen = static_cast<std::size_t>(chosen);
  return m;
}

CameraCalibration parse_camera(const YamlNode& n) {
  n.expect_map();
  n.allow_only({"name", "method", "pairs", "outliers", "reprojection_rms_px", "floor_rms_m", "intrinsics", "pose",
                "lens_model", "heldout_rms_px", "model_selection", "standard_deviations", "detection_model",
                "comparison"});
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
  if (auto m = n.child("lens_model")) c.lens_model = parse_lens_model(*m, false);
  if (auto h = n.child("heldout_rms_px")) c.heldout_rms_px = optional_double(*h);
  if (auto m = n.child("model_selection")) c.model_selection = parse_selection(*m);
  if (auto d = n.child("standard_deviations")) c.standard_deviations = parse_sigmas(*d);
  c.detection_model = parse_model(n["detection_model"], c);
  if (auto cmp = n.child("comparison")) {
    // Report only: read back for tools, not used by a run.
    for (const auto& e : cmp->elements()) {
      e.allow_only({"method", "reprojection_rms_px", "floor_rms_m", "fx", "k1", "position", "error", "cx", "cy", "k2",
                    "heldout_rms_px"});
      MethodReport r;
      r.method = e["method"].as_string();
      r.error = e.get_string("error", "");
      if (r.error.empty()) {
        r.reprojection_rms_px = e["reprojection_rms_px"].as_double();
        if (auto f = e.child("floor_rms_m")) r.floor_rms_m = optional_double(*f);
        r.fx = e.get_double("fx", 0.0);
        r.k1 = e.get_double("k1", 0.0);
        if (auto v = e.child("cx")) r.cx = v->as_double();
        if (auto v = e.child("cy")) r.cy = v->as_double();
        if (auto v = e.child("k2")) r.k2 = v->as_double();
        if (auto v = e.child("heldout_rms_px")) r.heldout_rms_px = optional_double(*v);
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

MethodReport method_report(const CalibrationResult& r) {
  MethodReport m;
  m.method = method_name(r.method);
  m.reprojection_rms_px = r.reprojection_rms_px;
  const CameraIntrinsics& k = r.camera.intrinsics();
  m.fx = k.fx;
  m.k1 = k.k1;
  m.cx = k.cx;
  m.cy = k.cy;
  m.k2 = k.k2;
  m.position = r.camera.pose().position;
  if (std::isfinite(r.heldout_rms_px)) m.heldout_rms_px = r.heldout_rms_px;
  return m;
}

void record_refinement(CameraCalibration& entry, const CalibrationResult& r) {
  if (r.method != CalibrationMethod::kHomography) entry.lens_model = r.model;
  entry.model_selection = r.selection;
  entry.standard_deviations = r.sigmas;
  entry.heldout_rms_px.reset();
  if (std::isfinite(r.heldout_rms_px)) entry.heldout_rms_px = r.heldout_rms_px;
}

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
