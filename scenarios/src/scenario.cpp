#include "scenarios/scenario.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include "scenarios/overrides.h"
#include "world/generator_config.h"
#include "world/grid_limits.h"
#include "world/input_error.h"
#include "world/map_server.h"
#include "world/yaml_reader.h"

namespace scenarios {
namespace {

using world::YamlNode;

// Top-level keys: ours, and the simulator's (sim::parse_simulator_config reads those).
const std::vector<std::string> kTopLevelKeys{"name",      "seed",   "duration", "world",   "robot", "robots",
                                             "laser",     "odometry", "controller", "obstacles", "events",
                                             "physics_hz", "cameras", "localizers", "init",   "outputs",
                                             "camera_layouts", "camera_layout", "camera_calibration", "source"};
// The keys a scenario over a log has: the rest describe the simulator.
const std::vector<std::string> kLogScenarioKeys{"name", "seed", "source", "localizers", "init", "outputs"};

struct LoadedWorld {
  world::WorldGeometry geometry;
  world::OccupancyGrid grid;
};

LoadedWorld load_world_key(const YamlNode& w) {
  w.expect_map();
  w.allow_only({"generator", "params", "file", "map", "resolution"});
  const int given = w.has("generator") + w.has("file") + w.has("map");
  if (given != 1) w.fail("expected exactly one of generator, file or map");
  LoadedWorld out;
  world::RasterizeOptions raster;
  if (auto r = w.child("resolution")) raster.resolution = world::in_range(*r, 0.01, 1.0);
  if (auto g = w.child("generator")) {
    const auto params = w.child("params");
    out.geometry = world::generate_world(g->as_string(), params ? &*params : nullptr, *g);
  } else if (w.has("params")) {
    w["params"].fail("params go with generator");
  } else if (auto f = w.child("file")) {
    out.geometry = world::load_world(f->resolve_path(f->as_string()));
  }
  if (auto m = w.child("map")) {
    if (w.has("resolution")) w["resolution"].fail("a map_server map has its own resolution");
    out.grid = world::load_map_server(m->resolve_path(m->as_string()));
    out.geometry = world::geometry_from_grid(out.grid);
  } else {
    if (auto problem = world::raster_size_problem(out.geometry, raster)) w.fail(*problem);
    out.grid = world::rasterize(out.geometry, raster);
  }
  return out;
}

bool valid_name(const std::string& s, bool plus = false) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && !(plus && c == '+')) return false;
  return true;
}

// camera_detections: {use: none | positive | negative | positive+negative, sigma: m, outlier_weight: 0..1,
//                     reset_share: 0..1 (0: off), reset_below: 0..1}
CameraDetectionSpec parse_camera_detections(const YamlNode& n) {
  n.expect_map();
  n.allow_only({"use", "sigma", "outlier_weight", "reset_share", "reset_below"});
  CameraDetectionSpec c;
  const std::string use = n.get_string("use", "none");
  if (use == "positive") c.positive = true;
  else if (use == "negative") c.negative = true;
  else if (use == "positive+negative") c.positive = c.negative = true;
  else if (use != "none") n["use"].fail("expected none, positive, negative or positive+negative");
  if (auto v = n.child("sigma")) c.sigma_m = world::in_range(*v, 1e-3, 10.0);
  if (auto v = n.child("outlier_weight")) c.model.outlier_weight = world::in_range(*v, 0.0, 0.999);
  if (auto v = n.child("reset_below")) c.resetting->below = world::in_range(*v, 1e-6, 1.0);
  if (auto v = n.child("reset_share")) {
    const double share = world::in_range(*v, 0.0, 0.9);
    if (share == 0.0) c.resetting.reset();
    else c.resetting->share = share;
  }
  if (!c.positive && (n.has("reset_share") || n.has("reset_below")))
    n.fail("reset_share and reset_below go with positive detections (use: positive or positive+negative)");
  return c;
}

world::Pose2 parse_pose(const YamlNode& n) {
  const std::vector<double> v = n.as_doubles();
  if (v.size() != 3) n.fail("expected a pose [x, y, theta] in metres and radians");
  return {v[0], v[1], v[2]};
}

OutputSpec parse_outputs(const YamlNode& n) {
  n.expect_map();
  n.allow_only({"snapshot_interval", "snapshot_times", "frames", "pixels_per_metre"});
  OutputSpec o;
  if (auto v = n.child("snapshot_interval")) o.snapshot_interval_s = world::non_negative(*v);
  if (auto v = n.child("snapshot_times"))
    for (const auto& e : v->elements()) o.snapshot_times.push_back(world::non_negative(e));
  o.frames = n.get_bool("frames", false);
  if (auto v = n.child("pixels_per_metre")) o.pixels_per_metre = world::in_range(*v, 1.0, 400.0);
  return o;
}

std::string camera_list(const std::vector<cameras::CameraConfig>& cams) {
  std::string s;
  for (const auto& c : cams) s += (s.empty() ? "" : ", ") + c.id;
  return s.empty() ? "none" : s;
}

// `camera_layouts` names subsets of `cameras` and `camera_layout` picks the
// one this run uses, so a study varies the cameras with one key
// (`--vary camera_layout=0,1,2,4,8`). Without `camera_layout`, every camera.
std::vector<cameras::CameraConfig> select_camera_layout(const YamlNode& root, std::vector<cameras::CameraConfig> all) {
  const auto layouts = root.child("camera_layouts");
  const auto chosen = root.child("camera_layout");
  if (!layouts) {
    if (chosen) chosen->fail("expected camera_layouts (named lists of camera ids) beside camera_layout");
    return all;
  }
  layouts->expect_map();
  if (layouts->size() == 0) layouts->fail("expected at least one named layout");
  std::map<std::string, std::vector<std::string>> named;
  for (const std::string& name : layouts->keys()) {
    const YamlNode list = (*layouts)[name];
    list.expect_sequence();
    std::vector<std::string>& ids = named[name];
    for (const auto& e : list.elements()) {
      const std::string id = e.as_string();
      if (std::none_of(all.begin(), all.end(), [&](const auto& c) { return c.id == id; }))
        e.fail("expected the id of a camera in cameras (" + camera_list(all) + "), got '" + id + "'");
      if (std::find(ids.begin(), ids.end(), id) != ids.end()) e.fail("camera '" + id + "' is listed twice");
      ids.push_back(id);
    }
  }
  if (!chosen) return all;
  const std::string name = chosen->as_string();
  const auto it = named.find(name);
  if (it == named.end()) {
    std::string known;
    for (const auto& [n, ids] : named) known += (known.empty() ? "" : ", ") + n;
    chosen->fail("expected one of camera_layouts' names (" + known + "), got '" + name + "'");
  }
  std::vector<cameras::CameraConfig> used;
  for (auto& c : all)  // in the order of `cameras`, whatever the layout's order
    if (std::find(it->second.begin(), it->second.end(), c.id) != it->second.end()) used.push_back(std::move(c));
  return used;
}

// The calibration files the cameras name (or `all_file` for every camera):
// each loaded once; it must hold every camera that names it, and every
// camera it holds must be one of the scenario's.
// `all_cameras` is the whole `cameras` list: a file for every camera serves
// every layout.
void load_calibrations(const YamlNode& root, Scenario& s, const std::vector<cameras::CameraConfig>& all_cameras,
                       const std::string& all_file) {
  std::map<std::string, cameras::CalibrationFile> files;
  for (std::size_t i = 0; i < s.cameras.size(); ++i) {
    cameras::CameraConfig& cam = s.cameras[i];
    if (!all_file.empty()) cam.calibration_file = all_file;
    if (cam.calibration_file.empty()) continue;
    auto blame = [&](const std::string& what) -> world::InputError {
      if (!all_file.empty()) return world::InputError(all_file, 0, "", what);
      std::size_t j = 0;  // its entry in the file (a layout may have dropped others before it)
      while (all_cameras[j].id != cam.id) ++j;
      const YamlNode key = root["cameras"].at(j)["calibration"];
      return world::InputError(key.file(), key.line(), key.key_path(), what);
    };
    auto it = files.find(cam.calibration_file);
    if (it == files.end()) {
      cameras::CalibrationFile f = cameras::load_calibration_file(cam.calibration_file);
      for (const auto& c : f.cameras)
        if (std::none_of(all_cameras.begin(), all_cameras.end(), [&](const auto& sc) { return sc.id == c.name; }))
          throw blame("calibration file names camera '" + c.name + "', which the scenario lacks (it has " +
                      camera_list(all_cameras) + ")");
      it = files.emplace(cam.calibration_file, std::move(f)).first;
    }
    const cameras::CameraCalibration* c = it->second.find(cam.id);
    if (!c) throw blame("calibration file " + cam.calibration_file + " lacks camera '" + cam.id + "'");
    if (c->camera.intrinsics().width != cam.intrinsics.width || c->camera.intrinsics().height != cam.intrinsics.height)
      throw blame("camera '" + cam.id + "' is calibrated for " + std::to_string(c->camera.intrinsics().width) + "x" +
                  std::to_string(c->camera.intrinsics().height) + " images, the scenario's are " +
                  std::to_string(cam.intrinsics.width) + "x" + std::to_string(cam.intrinsics.height));
    s.calibrations.emplace(cam.id, *c);
  }
}

// `localizers` (at least one, unique names), each with the scenario's `init` unless its own.
std::vector<LocalizerSpec> parse_localizers(const YamlNode& root, const world::OccupancyGrid& map) {
  InitSpec default_init;
  if (auto i = root.child("init")) default_init = parse_init(*i, map);
  const YamlNode locs = root["localizers"];
  if (!locs.is_sequence() || locs.size() == 0) locs.fail("expected a list of at least one localizer");
  std::vector<LocalizerSpec> out;
  std::set<std::string> names;
  for (const auto& l : locs.elements()) {
    LocalizerSpec spec = parse_localizer(l, map, default_init);
    if (!names.insert(spec.name).second) l["name"].fail("duplicate localizer name '" + spec.name + "'");
    out.push_back(std::move(spec));
  }
  return out;
}

// A scenario whose source is a recorded log: name, seed, source,
// localizers, init, outputs; the simulator's keys are refused by name.
Scenario parse_log_scenario(const YamlNode& root, const std::string& path) {
  for (const std::string& key : root.keys())
    if (std::find(kLogScenarioKeys.begin(), kLogScenarioKeys.end(), key) == kLogScenarioKeys.end() &&
        std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), key) != kTopLevelKeys.end())
      root[key].fail("goes with the simulator, not with a log source (the log is the run's world and length)");
  root.allow_only(kLogScenarioKeys);
  Scenario s;
  s.file = path;
  s.name = root.get_string("name", "");
  if (!valid_name(s.name)) root["name"].fail("expected a name of letters, digits, '_' or '-'");
  s.seed = 1;
  if (auto v = root.child("seed")) {
    const std::string text = v->as_string();
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 19)
      v->fail("expected a seed: a whole number in [0, 10^19)");
    s.seed = std::stoull(text);
  }
  s.log = parse_log_source(root["source"]);
  s.map = std::make_shared<const world::OccupancyGrid>(world::load_map_server(s.log->map));
  s.localizers = parse_localizers(root, *s.map);
  if (auto o = root.child("outputs")) s.outputs = parse_outputs(*o);
  return s;
}

// robot_detections: {use: none | positive, outlier_weight: 0..1, min_travel: m, min_turn: rad,
//                    reset_share: 0..0.9 (0: off), reset_below: 0..1, informative_below: m}
RobotDetectionSpec parse_robot_detections(const YamlNode& n) {
  n.expect_map();
  n.allow_only({"use", "outlier_weight", "min_travel", "min_turn", "reset_share", "reset_below", "informative_below"});
  RobotDetectionSpec r;
  const std::string use = n.get_string("use", "none");
  if (use == "positive") r.positive = true;
  else if (use != "none") n["use"].fail("expected none or positive");
  if (auto v = n.child("outlier_weight")) r.density.outlier_weight = world::in_range(*v, 0.0, 0.999);
  if (auto v = n.child("min_travel")) r.gate.min_travel_m = world::non_negative(*v);
  if (auto v = n.child("min_turn")) r.gate.min_turn_rad = world::non_negative(*v);
  if (auto v = n.child("informative_below")) r.informative_below_m = world::positive(*v);
  if (auto v = n.child("reset_below")) r.resetting->below = world::in_range(*v, 1e-6, 1.0);
  if (auto v = n.child("reset_share")) {
    const double share = world::in_range(*v, 0.0, 0.9);
    if (share == 0.0) r.resetting.reset();
    else r.resetting->share = share;
  }
  return r;
}

// Everything after the overrides: the scenario's keys, checked strictly.
Scenario parse_scenario(const YamlNode& root, const std::string& path, const std::string& calibration_file) {
  if (root.has("source")) {
    if (!calibration_file.empty())
      throw world::InputError(calibration_file, 0, "", "a log source names its calibration file in source.calibration");
    return parse_log_scenario(root, path);
  }
  root.allow_only(kTopLevelKeys);

  Scenario s;
  s.file = path;
  s.name = root.get_string("name", "");
  if (!valid_name(s.name)) root["name"].fail("expected a name of letters, digits, '_' or '-'");
  LoadedWorld w = load_world_key(root["world"]);
  s.geometry = std::move(w.geometry);
  s.map = std::make_shared<const world::OccupancyGrid>(std::move(w.grid));
  s.sim = sim::parse_simulator_config(root, s.geometry);
  s.seed = s.sim.seed;
  s.duration_s = s.sim.duration_s;

  s.localizers = parse_localizers(root, *s.map);
  s.robots.clear();
  for (std::size_t k = 0; k < s.sim.robots.size(); ++k) {
    RobotSpec r;
    r.id = s.sim.robots[k].id;
    if (root.has("robots"))
      if (auto init = root["robots"].at(k).child("init")) {
        r.init = parse_init(*init, *s.map);
        if (r.init->mode == InitSpec::Mode::kFirstReference)
          (*init)["mode"].fail("first goes with a log source (source: {log: ...})");
      }
    if (root.has("robots"))
      if (auto cams = root["robots"].at(k).child("cameras"))
        r.cameras = cameras::parse_mounted_camera_configs(*cams, k, s.sim.physics_hz);
    s.robots.push_back(std::move(r));
  }
  for (std::size_t i = 0; i < s.localizers.size(); ++i)
    if (s.localizers[i].init.mode == InitSpec::Mode::kFirstReference) {
      const YamlNode l = root["localizers"].at(i);
      (l.has("init") ? l["init"]["mode"] : root["init"]["mode"]).fail("first goes with a log source (source: {log: ...})");
    }
  if (auto c = root.child("cameras")) s.cameras = cameras::parse_camera_configs(*c, s.geometry, s.sim.physics_hz);
  const std::vector<cameras::CameraConfig> all_cameras = s.cameras;
  s.cameras = select_camera_layout(root, s.cameras);
  // Camera ids are the team's: fixed and mounted together.
  std::vector<cameras::CameraConfig> every_camera = s.cameras;
  for (std::size_t k = 0; k < s.robots.size(); ++k)
    for (std::size_t c = 0; c < s.robots[k].cameras.size(); ++c) {
      const std::string& id = s.robots[k].cameras[c].id;
      for (const auto& other : every_camera)
        if (other.id == id) root["robots"].at(k)["cameras"].at(c)["id"].fail("duplicate camera id '" + id + "'");
      every_camera.push_back(s.robots[k].cameras[c]);
    }
  cameras::check_camera_events(root, every_camera);
  // `camera_calibration: FILE` is `--calibration FILE` as a key, so a study
  // can vary it (`truth`: the simulator's cameras); the command line wins.
  std::string all_file = calibration_file;
  if (auto c = root.child("camera_calibration"); c && all_file.empty()) {
    const std::string value = c->as_string();
    if (value.empty()) c->fail("expected truth or a calibration file from dsmcl calibrate");
    if (value != "truth") all_file = c->resolve_path(value);
  }
  if (!all_file.empty() && s.cameras.empty())
    throw world::InputError(all_file, 0, "", "the scenario has no cameras to calibrate");
  load_calibrations(root, s, all_cameras, all_file);
  // An analytic camera reports nothing when it does not see the robot: no
  // frame, so no evidence for a negative update.
  for (std::size_t i = 0; i < s.localizers.size(); ++i)
    for (const auto& cam : s.cameras)
      if (s.localizers[i].cameras.negative && cam.detector == cameras::CameraConfig::Detector::kAnalytic)
        root["localizers"].at(i)["camera_detections"]["use"].fail(
            "negative detections need rendered cameras (camera '" + cam.id + "' is analytic: it reports nothing without the robot)");
  if (auto o = root.child("outputs")) s.outputs = parse_outputs(*o);
  // A snapshot is the whole map at pixels_per_metre: refuse sizes no picture should have.
  const double snapshot_px = s.map->width() * s.map->resolution() * s.outputs.pixels_per_metre * s.map->height() *
                             s.map->resolution() * s.outputs.pixels_per_metre;
  const bool snapshots = s.outputs.snapshot_interval_s > 0 || !s.outputs.snapshot_times.empty();
  if (snapshots && snapshot_px > 1e8) {
    const std::string what = "expected snapshots of at most 10^8 pixels, this map at " +
                             std::to_string(s.outputs.pixels_per_metre) + " pixels per metre would be " +
                             std::to_string(static_cast<long long>(snapshot_px));
    if (auto o = root.child("outputs"); o && o->has("pixels_per_metre")) (*o)["pixels_per_metre"].fail(what);
    root["world"].fail(what + " (lower outputs.pixels_per_metre)");
  }
  return s;
}

}  // namespace

InitSpec parse_init(const YamlNode& n, const world::OccupancyGrid& grid) {
  n.expect_map();
  n.allow_only({"mode", "pose", "sigma"});
  InitSpec s;
  const std::string mode = n.get_string("mode", "global");
  if (mode == "global") {
    s.mode = InitSpec::Mode::kGlobal;
    if (n.has("pose") || n.has("sigma")) n.fail("pose and sigma go with mode: pose");
  } else if (mode == "first") {
    s.mode = InitSpec::Mode::kFirstReference;
    if (n.has("pose")) n.fail("pose goes with mode: pose (first takes the log's first reference pose)");
    if (auto sg = n.child("sigma")) {
      const std::vector<double> v = sg->as_doubles();
      if (v.size() != 3 || v[0] < 0 || v[1] < 0 || v[2] < 0) sg->fail("expected [sx, sy, stheta], each >= 0");
      s.sigma = {v[0], v[1], v[2]};
    }
  } else if (mode == "pose") {
    s.mode = InitSpec::Mode::kPose;
    const YamlNode pose = n["pose"];
    s.pose = parse_pose(pose);
    if (!grid.is_free(s.pose.translation())) pose.fail("expected a pose on free space of the map");
    if (auto sg = n.child("sigma")) {
      const std::vector<double> v = sg->as_doubles();
      if (v.size() != 3 || v[0] < 0 || v[1] < 0 || v[2] < 0) sg->fail("expected [sx, sy, stheta], each >= 0");
      s.sigma = {v[0], v[1], v[2]};
    }
  } else {
    n["mode"].fail("expected global, pose or first");
  }
  return s;
}

LocalizerSpec parse_localizer(const YamlNode& entry, const world::OccupancyGrid& map, const InitSpec& default_init,
                              const std::optional<std::string>& default_name) {
  entry.expect_map();
  LocalizerSpec spec;
  if (entry.has("name") || !default_name) {
    const YamlNode name = entry["name"];
    spec.name = name.as_string();
    if (!valid_name(spec.name, true)) name.fail("expected a name of letters, digits, '_', '-' or '+'");
  } else {
    spec.name = *default_name;
  }
  spec.config = localization::parse_mcl_config(entry);
  if (auto c = entry.child("camera_detections")) spec.cameras = parse_camera_detections(*c);
  if (auto r = entry.child("robot_detections")) spec.robots = parse_robot_detections(*r);
  spec.init = entry.has("init") ? parse_init(entry["init"], map) : default_init;
  return spec;
}

Scenario log_scenario(const LogRunRequest& r) {
  Scenario s;
  s.file = r.source.log;
  s.name = r.name;
  s.seed = r.seed;
  s.log = r.source;
  s.map = std::make_shared<const world::OccupancyGrid>(world::load_map_server(r.source.map));
  // The scenario loader's parser for one localizers entry: name checked,
  // config validated, the entry's own init block read the same way.
  const world::YamlNode empty = world::YamlNode::load_string("{}", r.source.log);
  LocalizerSpec spec = parse_localizer(r.localizer ? *r.localizer : empty, *s.map, InitSpec{}, std::string("mcl"));
  if (r.init) spec.init = *r.init;
  s.localizers.push_back(std::move(spec));
  s.outputs.snapshot_interval_s = r.snapshot_interval_s;
  return s;
}

Scenario load_scenario(const std::string& path, const LoadOptions& options) {
  // Parse and check duplicates on the file as written, then apply overrides.
  const YamlNode as_written = YamlNode::load_file(path);
  // The same tree (not a clone: YAML::Clone drops the line marks); overrides write into it.
  YAML::Node tree = as_written.raw();
  std::vector<Override> overrides;
  for (const auto& text : options.overrides) overrides.push_back(parse_override(text));
  if (options.seed) overrides.push_back(parse_override("seed=" + std::to_string(*options.seed)));
  if (!tree.IsMap()) as_written.fail("expected a scenario mapping (name, world, localizers, ...)");
  apply_overrides(tree, overrides);
  try {
    return parse_scenario(YamlNode(tree, path, ""), path, options.calibration_file);
  } catch (const world::InputError& e) {
    throw blame_override(e, overrides, path);
  }
}

}  // namespace scenarios
