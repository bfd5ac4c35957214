#include "run_folder/metrics_csv.h"

#include <stdexcept>

#include "csv_reader.h"
#include "run_folder/text.h"
#include "world/decimal_text.h"

namespace run_folder {

std::string metrics_csv_header() {
  std::string h;
  for (const char* name : kMetricsColumnNames) h += (h.empty() ? "" : ",") + std::string(name);
  return h + "\n";
}

void append_metrics_csv_row(std::string& row, const std::string& localizer, const MetricsRow& r,
                            const std::string& robot) {
  // In MetricsColumn order.
  const auto field = [&row](double v, int decimals) {
    world::append_fixed(row, v, decimals);
    row += ',';
  };
  field(r.t, 6);
  row += csv_field(localizer);
  row += ',';
  for (double v : {r.truth.x, r.truth.y, r.truth.theta, r.estimate.x, r.estimate.y, r.estimate.theta, r.error_m})
    field(v, 6);
  field(r.error_theta_deg, 4);
  field(r.sample_error_m, 6);
  row += std::to_string(r.particles);
  row += ',';
  field(r.neff, 2);
  field(r.position_sd_m, 6);
  world::append_fixed(row, r.beams_within_10cm, 4);
  row += ',';
  row += csv_field(robot);
  row += '\n';
}

MetricsCsvWriter::MetricsCsvWriter(const std::string& path) : out_(path, std::ios::trunc) {
  if (!out_) throw std::runtime_error(path + ": cannot open for writing");
  out_ << metrics_csv_header();
  out_.flush();
}

void MetricsCsvWriter::write(const std::string& localizer, const MetricsRow& r, const std::string& robot) {
  row_.clear();
  append_metrics_csv_row(row_, localizer, r, robot);
  out_.write(row_.data(), static_cast<std::streamsize>(row_.size()));
  out_.flush();
}

std::vector<MetricsColumn> all_metrics_columns() {
  std::vector<MetricsColumn> all;
  for (std::size_t i = 0; i < kMetricsColumns; ++i) all.push_back(static_cast<MetricsColumn>(i));
  return all;
}

std::vector<MetricsCsvRow> read_metrics_csv(const std::string& path, const std::vector<MetricsColumn>& columns) {
  detail::CsvReader in(path);
  std::vector<std::pair<MetricsColumn, std::size_t>> at;  // column, its index in the file
  for (MetricsColumn c : columns) {
    const bool before_teams = c == MetricsColumn::robot && !in.has_column(metrics_column_name(c));
    if (!before_teams) at.emplace_back(c, in.column(metrics_column_name(c)));
  }
  std::vector<MetricsCsvRow> rows;
  std::vector<std::string> f;
  int line = 0;
  while (in.next(f, line)) {
    MetricsCsvRow row;
    row.line = line;
    MetricsRow& v = row.values;
    for (const auto& [c, i] : at) {
      const auto number = [&] { return detail::csv_number(f[i], path, line, metrics_column_name(c)); };
      switch (c) {
        case MetricsColumn::t: v.t = number(); break;
        case MetricsColumn::localizer: row.localizer = f[i]; break;
        case MetricsColumn::true_x: v.truth.x = number(); break;
        case MetricsColumn::true_y: v.truth.y = number(); break;
        case MetricsColumn::true_theta: v.truth.theta = number(); break;
        case MetricsColumn::est_x: v.estimate.x = number(); break;
        case MetricsColumn::est_y: v.estimate.y = number(); break;
        case MetricsColumn::est_theta: v.estimate.theta = number(); break;
        case MetricsColumn::error_m: v.error_m = number(); break;
        case MetricsColumn::error_theta_deg: v.error_theta_deg = number(); break;
        case MetricsColumn::sample_error_m: v.sample_error_m = number(); break;
        case MetricsColumn::particles: v.particles = detail::csv_count(f[i], path, line, "particles"); break;
        case MetricsColumn::neff: v.neff = number(); break;
        case MetricsColumn::position_sd_m: v.position_sd_m = number(); break;
        case MetricsColumn::beams_within_10cm: v.beams_within_10cm = number(); break;
        case MetricsColumn::robot: row.robot = f[i]; break;
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<MetricsRow> rows_of(const std::vector<MetricsCsvRow>& rows, const std::string& localizer) {
  std::vector<MetricsRow> out;
  for (const MetricsCsvRow& r : rows)
    if (r.localizer == localizer) out.push_back(r.values);
  return out;
}

std::vector<MetricsRow> rows_of(const std::vector<MetricsCsvRow>& rows, const std::string& localizer,
                                const std::string& robot) {
  std::vector<MetricsRow> out;
  for (const MetricsCsvRow& r : rows)
    if (r.localizer == localizer && r.robot == robot) out.push_back(r.values);
  return out;
}

}  // namespace run_folder
