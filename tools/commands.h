#pragma once
// The dsmcl sub-commands. Each has an options struct, a run_<name>_command
// that returns the process exit code and throws world::InputError for bad
// input (main turns it into one line and exit 2), and a <name>_command()
// that binds its command-line options to the struct (command.h), written in
// the command's own file.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "command.h"
#include "world/robot_description.h"

namespace tools {

struct WorldCommandOptions {
  std::string world_file;             // world geometry YAML or map_server YAML
  std::string generator;              // or a generator name
  std::vector<std::string> params;    // generator parameters, key=value
  std::string out_png;                // bird's-eye picture
  std::string save_map;               // optional map_server YAML to write
  std::string save_world;             // optional world YAML to write (generators)
  double resolution = 0.05;           // metres per cell when rasterizing
  double pixels_per_metre = 40.0;
};
int run_world_command(const WorldCommandOptions& options);
Command world_command();

struct RunCommandOptions {
  std::string scenario;
  std::string out_dir;                 // default runs/<name>_seed<seed>
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;       // --set key.path=value
  std::string calibration;             // a calibration file for every camera (dsmcl calibrate)
  std::string record_log;              // also write the run's stream as a CARMEN log
  std::string write_marker;            // also write the cameras' marker detector (cameras::MarkerDetector::save)
  bool overwrite = false;
  bool frames = false;
  bool quiet = false;
  bool profile = false;                // print where the time went; also into summary.json
};
int run_run_command(const RunCommandOptions& options);
Command run_command();

struct RenderCommandOptions {
  std::string scenario;
  std::string at;  // "T1,T2,..."
  std::string out_dir;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;
  bool overwrite = false;
};
int run_render_command(const RenderCommandOptions& options);
Command render_command();

struct SweepCommandOptions {
  std::string scenario;
  std::string seeds;                  // "1-20", "1,3,5"
  std::vector<std::string> vary;      // key.path=v1,v2,...
  std::vector<std::string> sets;      // --set for every run
  std::string calibration;
  std::string out_dir;
  int jobs = 0;                       // 0: one per core (with --slurm: 1 per task)
  std::string shard;                  // "i/n"; empty: all
  bool slurm = false;                 // write DIR/sweep.slurm instead of running
  bool submit = false;                // and submit it with sbatch
  int tasks = 0;                      // array tasks; 0: one per run (at most 1000)
  std::vector<std::string> sbatch;    // extra #SBATCH directives
};
int run_sweep_command(const SweepCommandOptions& options);
Command sweep_command();

struct PlotCommandOptions {
  std::vector<std::string> inputs;  // sweep folders or run folders
  std::string out;                  // FILE.png or FILE.pdf; FILE.csv and FILE.md beside it
  std::string metric = "error";     // error | sample_error | particles
  bool log_y = false;
  std::string title;
  std::string by;          // comma-separated varied keys to group by (empty: every varied key)
  std::string localizers;  // comma-separated localizers to draw (empty: all)
};
int run_plot_command(const PlotCommandOptions& options);
Command plot_command();

struct ReplayCommandOptions {
  std::string log;        // CARMEN log, ROS 1 bag (.bag), ROS 2 bag (.mcap, .db3, folder): --log or positional
  std::string log_positional;
  std::vector<std::string> topics;       // role=name: scan, odom, reference (the bag players' *_topic options)
  bool list = false;                     // print the bag's topics and stop
  std::string map;        // map_server YAML
  std::string localizer;  // YAML: the keys of one scenario localizers entry (optional)
  std::string init;       // global | first | x,y,theta; empty: the localizer file's init, else global
  std::string out_dir;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;         // overrides of the localizer's keys
  std::vector<std::string> log_options;  // the player's options, key=value
  double snapshot_interval = 0.0;        // seconds of log time; 0: none
  std::string calibration;               // calibration file for the log's CAMDET / CAMNODET lines or images
  std::string marker;                    // marker detector file for a bag's camera images
  bool overwrite = false;
  bool quiet = false;
};
int run_replay_command(const ReplayCommandOptions& options);
Command replay_command();

struct CalibrateCommandOptions {
  std::string scenario;                   // calibrate a scenario's cameras (the simulator), or
  std::string log;                        // a CARMEN log's CAMDET lines or a bag's images (with marker), or
  std::string marker;                     // --log of a bag: the marker detector file
  std::vector<std::string> topics;        // --log of a bag: role=NAME (replay's --topic)
  std::string from_pairs;                 // a CSV of pairs (camera,x,y,z,u,v)
  std::string image_size;                 // --from-pairs: WIDTHxHEIGHT of every camera
  bool separate_fy = false;               // fx and fy estimated apart (the principal point then held)
  std::string out;                        // the calibration file to write
  std::string pose_source = "truth";      // truth | estimate
  std::string method = "tsai";            // whose camera is written: tsai | opencv | homography | both
                                          // (both: the one of tsai and opencv with the lower held-out RMS)
  std::vector<std::string> cameras;       // scenario: which cameras (default all)
  std::vector<std::string> camera_sizes;  // log: id=WIDTHxHEIGHT per camera
  std::string map;                        // log, estimate: map_server YAML
  std::string record_log;                 // scenario: also write the drive as a CARMEN log
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;          // scenario overrides
  int pairs = 200;                        // pairs per camera
  double spacing = 0.2;                   // metres between kept pairs
  double marker_height = world::default_marker_height();  // log: metres (a scenario knows its robot)
  bool overwrite = false;
  bool quiet = false;
};
int run_calibrate_command(const CalibrateCommandOptions& options);
Command calibrate_command();

}  // namespace tools
