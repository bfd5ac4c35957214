#include "run_folder/events_csv.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "csv_reader.h"
#include "run_folder/text.h"

namespace run_folder {
namespace {

void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) return;
  char b[64];
  std::snprintf(b, sizeof b, "%.6f", v);
  out += b;
}

}  // namespace

std::string events_csv_header() {
  std::string h;
  for (const char* name : kEventsColumnNames) h += (h.empty() ? "" : ",") + std::string(name);
  return h + "\n";
}

void append_events_csv_row(std::string& out, const world::Event& e) {
  append_number(out, e.stamp);
  out += ',';
  out += csv_field(e.kind);
  out += ',';
  out += csv_field(e.source);
  out += ',';
  append_number(out, e.x);
  out += ',';
  append_number(out, e.y);
  out += ',';
  out += csv_field(e.detail);
  out += '\n';
}

EventsCsvWriter::EventsCsvWriter(const std::string& path) : out_(path, std::ios::trunc) {
  if (!out_) throw std::runtime_error(path + ": cannot open for writing");
  out_ << events_csv_header();
}

void EventsCsvWriter::write(const world::Event& e) {
  row_.clear();
  append_events_csv_row(row_, e);
  out_.write(row_.data(), static_cast<std::streamsize>(row_.size()));
}

std::vector<EventsCsvRow> read_events_csv(const std::string& path) {
  detail::CsvReader in(path);
  std::array<std::size_t, kEventsColumns> at{};
  for (std::size_t c = 0; c < kEventsColumns; ++c) at[c] = in.column(kEventsColumnNames[c]);
  std::vector<EventsCsvRow> rows;
  std::vector<std::string> f;
  int line = 0;
  const auto field = [&](EventsColumn c) -> const std::string& { return f[at[static_cast<std::size_t>(c)]]; };
  const auto number = [&](EventsColumn c) { return detail::csv_number(field(c), path, line, events_column_name(c)); };
  while (in.next(f, line)) {
    EventsCsvRow row;
    row.line = line;
    row.event.stamp = number(EventsColumn::t);
    row.event.kind = field(EventsColumn::kind);
    row.event.source = field(EventsColumn::source);
    row.event.x = number(EventsColumn::x);
    row.event.y = number(EventsColumn::y);
    row.event.detail = field(EventsColumn::detail);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace run_folder
