// dsmcl: the command line. Exit codes: 0 success, 2 bad input (one line on
// stderr naming file, line or key), 1 internal error.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "commands.h"
#include "map_command.h"
#include "world/input_error.h"

int main(int argc, char** argv) {
  CLI::App app{"dsmcl: Monte Carlo localization with distributed environmental cameras"};
  app.set_version_flag("--version", std::string("dsmcl ") + DSMCL_VERSION);
  app.require_subcommand(0, 1);

  tools::WorldCommandOptions world_opts;
  CLI::App* world_cmd = app.add_subcommand("world", "Draw a world file, a map or a generated world to PNG (bird's-eye)");
  world_cmd->add_option("--world", world_opts.world_file, "World geometry YAML or map_server map YAML");
  world_cmd->add_option("--generator", world_opts.generator, "Generator: office, corridor, symmetric_corridor");
  world_cmd->add_option("--param", world_opts.params, "Generator parameter key=value (repeatable)");
  world_cmd->add_option("--out", world_opts.out_png, "PNG to write")->required();
  world_cmd->add_option("--save-map", world_opts.save_map, "Also write the occupancy grid as map_server YAML + PGM");
  world_cmd->add_option("--save-world", world_opts.save_world, "Also write the generated world as world YAML");
  world_cmd->add_option("--resolution", world_opts.resolution, "Grid resolution in metres per cell")->capture_default_str();
  world_cmd->add_option("--ppm", world_opts.pixels_per_metre, "Picture scale in pixels per metre")->capture_default_str();

  tools::RunCommandOptions run_opts;
  CLI::App* run_cmd = app.add_subcommand("run", "Run a scenario headless and write its run folder");
  run_cmd->add_option("scenario", run_opts.scenario, "Scenario YAML")->required();
  run_cmd->add_option("--out", run_opts.out_dir, "Run folder (default runs/<name>_seed<seed>)");
  run_cmd->add_option("--seed", run_opts.seed, "Replace the scenario's seed");
  run_cmd->add_option("--set", run_opts.sets, "Override a scenario key: key.path=value (repeatable)");
  run_cmd->add_option("--calibration", run_opts.calibration, "Calibration file (dsmcl calibrate) for every camera");
  run_cmd->add_flag("--overwrite", run_opts.overwrite, "Replace an existing run folder");
  run_cmd->add_flag("--frames", run_opts.frames, "Write camera frames to frames/");
  run_cmd->add_flag("--quiet", run_opts.quiet, "No progress line");

  tools::RenderCommandOptions render_opts;
  CLI::App* render_cmd = app.add_subcommand("render", "Write belief snapshots (and camera frames) at given times");
  render_cmd->add_option("scenario", render_opts.scenario, "Scenario YAML")->required();
  render_cmd->add_option("--at", render_opts.at, "Times in seconds, comma separated: 5,10,30")->required();
  render_cmd->add_option("--out", render_opts.out_dir, "Output folder")->required();
  render_cmd->add_option("--seed", render_opts.seed, "Replace the scenario's seed");
  render_cmd->add_option("--set", render_opts.sets, "Override a scenario key: key.path=value (repeatable)");
  render_cmd->add_flag("--overwrite", render_opts.overwrite, "Replace an existing output folder");

  tools::MapCommandOptions map_opts;
  CLI::App* map_cmd = app.add_subcommand("map", "Build an occupancy map (map_server YAML + PGM) from a log with reference poses");
  map_cmd->add_option("--log", map_opts.log, "CARMEN log with reference poses")->required();
  map_cmd->add_option("--out", map_opts.out_yaml, "Map YAML to write (the PGM goes beside it)")->required();
  map_cmd->add_option("--resolution", map_opts.resolution, "Metres per cell")->capture_default_str();

  tools::ReplayCommandOptions replay_opts;
  CLI::App* replay_cmd = app.add_subcommand("replay", "Run a localizer on a real log (CARMEN or ROS 1 bag) against a map");
  replay_cmd->add_option("--log", replay_opts.log, "CARMEN log, or ROS 1 bag (.bag)")->required();
  replay_cmd->add_option("--map", replay_opts.map, "map_server map YAML")->required();
  replay_cmd->add_option("--localizer", replay_opts.localizer, "YAML with the keys of one scenario localizer");
  replay_cmd->add_option("--init", replay_opts.init, "global, first (the log's first reference pose) or x,y,theta")
      ->capture_default_str();
  replay_cmd->add_option("--out", replay_opts.out_dir, "Run folder")->required();
  replay_cmd->add_option("--seed", replay_opts.seed, "Random seed (default 1)");
  replay_cmd->add_option("--set", replay_opts.sets, "Override a localizer key: key.path=value (repeatable)");
  replay_cmd->add_option("--log-option", replay_opts.log_options,
                         "Log player option key=value (CARMEN: beam_angles, range_max, range_min, corrected_log, "
                         "corrupt_lines; bag: scan_topic, odometry, odometry_topic, odom_frame, base_frame, interpolate_odometry)");
  replay_cmd->add_option("--snapshot-interval", replay_opts.snapshot_interval, "Seconds of log time between snapshots");
  replay_cmd->add_flag("--overwrite", replay_opts.overwrite, "Replace an existing run folder");
  replay_cmd->add_flag("--quiet", replay_opts.quiet, "No progress line");

  tools::CalibrateCommandOptions cal_opts;
  CLI::App* cal_cmd = app.add_subcommand("calibrate", "Calibrate the cameras from the robot: a scenario's calibration drive, or a log's CAMDET lines");
  cal_cmd->add_option("scenario", cal_opts.scenario, "Scenario YAML (or use --log)");
  cal_cmd->add_option("--log", cal_opts.log, "CARMEN log with CAMDET lines and reference poses (TRUEPOS)");
  cal_cmd->add_option("--out", cal_opts.out, "Calibration YAML to write")->required();
  cal_cmd->add_option("--pose-source", cal_opts.pose_source, "Where the robot's position comes from: truth or estimate")
      ->capture_default_str();
  cal_cmd->add_option("--method", cal_opts.method, "Method whose camera is written: tsai, opencv, homography")
      ->capture_default_str();
  cal_cmd->add_option("--camera", cal_opts.cameras, "Scenario: a camera to calibrate (repeatable; default all)");
  cal_cmd->add_option("--camera-size", cal_opts.camera_sizes, "Log: id=WIDTHxHEIGHT for each camera (repeatable)");
  cal_cmd->add_option("--map", cal_opts.map, "Log with --pose-source estimate: map_server map YAML");
  cal_cmd->add_option("--record-log", cal_opts.record_log, "Scenario: also write the drive as a CARMEN log (CAMDET lines)");
  cal_cmd->add_option("--seed", cal_opts.seed, "Replace the scenario's seed");
  cal_cmd->add_option("--set", cal_opts.sets, "Override a scenario key: key.path=value (repeatable)");
  cal_cmd->add_option("--pairs", cal_opts.pairs, "Pairs per camera")->capture_default_str();
  cal_cmd->add_option("--spacing", cal_opts.spacing, "Metres between kept pairs")->capture_default_str();
  cal_cmd->add_option("--marker-height", cal_opts.marker_height, "Log: height of the marker plane, metres")
      ->capture_default_str();
  cal_cmd->add_flag("--overwrite", cal_opts.overwrite, "Replace an existing calibration file");
  cal_cmd->add_flag("--quiet", cal_opts.quiet, "No progress line");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version arrive here as "errors" with exit code 0.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "dsmcl: " << e.what() << " (see dsmcl --help)\n";
    return 2;
  }

  try {
    if (app.got_subcommand(world_cmd)) return tools::run_world_command(world_opts);
    if (app.got_subcommand(run_cmd)) return tools::run_run_command(run_opts);
    if (app.got_subcommand(render_cmd)) return tools::run_render_command(render_opts);
    if (app.got_subcommand(map_cmd)) return tools::run_map_command(map_opts);
    if (app.got_subcommand(replay_cmd)) return tools::run_replay_command(replay_opts);
    if (app.got_subcommand(cal_cmd)) return tools::run_calibrate_command(cal_opts);
    std::cout << app.help();
    return 0;
  } catch (const world::InputError& e) {
    std::cerr << "dsmcl: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dsmcl: internal error: " << e.what() << "\n";
    return 1;
  }
}
