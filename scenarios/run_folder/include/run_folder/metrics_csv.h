#pragma once
// metrics.csv: one row per localizer per laser scan (DESIGN.md "Run
// folder"). Its columns, in file order:
//   t,localizer,true_x,true_y,true_theta,est_x,est_y,est_theta,error_m,
//   error_theta_deg,sample_error_m,particles,neff,position_sd_m,beams_within_10cm,robot
// (`robot`, the robot's id, appended for teams: "robot" for a lone robot and
// a log; a file written before it lacks the column and reads as "robot").
// Numbers are fixed-point (world/decimal_text.h: 6 decimals, error_theta_deg
// and beams_within_10cm 4, neff 2); a NaN or infinity is an empty field;
// the localizer's name and the robot's id are quoted when they hold a comma or a quote.

#include <array>
#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

#include "world/pose2.h"

namespace run_folder {

// One metrics.csv row (one localizer, one laser scan), less the localizer's name.
struct MetricsRow {
  double t = 0.0;  // seconds since the start of the run
  world::Pose2 truth, estimate;
  double error_m = 0.0;          // |estimate - truth| position
  double error_theta_deg = 0.0;  // |heading difference|
  double sample_error_m = 0.0;   // the paper's: mean distance of all samples from the truth
  std::size_t particles = 0;
  double neff = 0.0;
  double position_sd_m = 0.0;      // sqrt(var x + var y) of the heaviest cluster (the estimate), not of all particles
  double beams_within_10cm = 0.0;  // share of the scan's beams ending within 0.1 m of a map obstacle, at the estimate
};

// The columns, in file order; metrics_column_name gives each one's header name.
enum class MetricsColumn {
  t,
  localizer,
  true_x,
  true_y,
  true_theta,
  est_x,
  est_y,
  est_theta,
  error_m,
  error_theta_deg,
  sample_error_m,
  particles,
  neff,
  position_sd_m,
  beams_within_10cm,
  robot,
};
inline constexpr std::size_t kMetricsColumns = 16;
inline constexpr std::array<const char*, kMetricsColumns> kMetricsColumnNames = {
    "t",     "localizer",       "true_x",         "true_y",    "true_theta", "est_x",         "est_y",
    "est_theta", "error_m",     "error_theta_deg", "sample_error_m", "particles", "neff", "position_sd_m",
    "beams_within_10cm", "robot"};
inline constexpr const char* kLoneRobotId = "robot";
inline const char* metrics_column_name(MetricsColumn c) { return kMetricsColumnNames[static_cast<std::size_t>(c)]; }

// The header line, "t,localizer,...,beams_within_10cm,robot\n".
std::string metrics_csv_header();
// Appends one row, its newline included.
void append_metrics_csv_row(std::string& out, const std::string& localizer, const MetricsRow& row,
                            const std::string& robot = kLoneRobotId);

// Writes metrics.csv (or a .partial of it) as a run goes: the header at
// once, then each row whole in one write, flushed, so that a run killed
// outright leaves every row it had and no half row.
class MetricsCsvWriter {
 public:
  // Creates or truncates `path`; throws std::runtime_error naming it on failure.
  explicit MetricsCsvWriter(const std::string& path);
  void write(const std::string& localizer, const MetricsRow& row, const std::string& robot = kLoneRobotId);
  void close() { out_.close(); }

 private:
  std::ofstream out_;
  std::string row_;  // reused: no allocation per row
};

// A row read back, with the localizer's name and the line it was on (1 is the header).
struct MetricsCsvRow {
  int line = 0;
  std::string localizer;
  std::string robot = kLoneRobotId;
  MetricsRow values;
};

// Every column, for read_metrics_csv.
std::vector<MetricsColumn> all_metrics_columns();

// Reads `path`'s rows in file order. Only `columns` are required in the
// header and parsed (the others stay at MetricsRow's defaults): a reader of
// many runs (dsmcl plot) reads the few it draws; `robot` alone may be
// missing (a file from before teams: every row the lone robot's). Columns are found by their
// header name, in any order. Throws world::InputError naming the file and,
// where there is one, the line and column: no file, no header line, a
// column missing from the header, a row with another field count than the
// header's, a field that is not a number (particles: not a whole number).
std::vector<MetricsCsvRow> read_metrics_csv(const std::string& path,
                                            const std::vector<MetricsColumn>& columns = all_metrics_columns());

// The rows of one localizer (of every robot), in file order.
std::vector<MetricsRow> rows_of(const std::vector<MetricsCsvRow>& rows, const std::string& localizer);
// The rows of one robot's localizer, in file order.
std::vector<MetricsRow> rows_of(const std::vector<MetricsCsvRow>& rows, const std::string& localizer,
                                const std::string& robot);

}  // namespace run_folder
