#pragma once
// events.csv: what happened in the run (detections, kidnaps, cameras off
// and on, calibration), one world::Event a row:
//   t,kind,source,x,y,detail
// t, x and y "%.6f" (a NaN or infinity: empty), the texts quoted when they
// hold a comma, a quote or a newline.

#include <array>
#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

#include "world/measurements.h"

namespace run_folder {

enum class EventsColumn { t, kind, source, x, y, detail };
inline constexpr std::size_t kEventsColumns = 6;
inline constexpr std::array<const char*, kEventsColumns> kEventsColumnNames = {"t", "kind", "source", "x", "y", "detail"};
inline const char* events_column_name(EventsColumn c) { return kEventsColumnNames[static_cast<std::size_t>(c)]; }

// The header line, "t,kind,source,x,y,detail\n".
std::string events_csv_header();
// Appends one row, its newline included.
void append_events_csv_row(std::string& out, const world::Event& event);

// Writes events.csv (or a .partial of it): the header at once, then a row
// per event (buffered: events are few, and none is needed to resume a run).
class EventsCsvWriter {
 public:
  // Creates or truncates `path`; throws std::runtime_error naming it on failure.
  explicit EventsCsvWriter(const std::string& path);
  void write(const world::Event& event);
  void close() { out_.close(); }

 private:
  std::ofstream out_;
  std::string row_;
};

// An event read back, with the line its row starts on (1 is the header).
struct EventsCsvRow {
  int line = 0;
  world::Event event;  // event.stamp from t; x, y NaN where empty
};

// Reads `path`'s rows in file order. Throws world::InputError naming the
// file and, where there is one, the line and column: no file, no header
// line, a column missing from the header, a row with another field count
// than the header's, a t, x or y that is not a number.
std::vector<EventsCsvRow> read_events_csv(const std::string& path);

}  // namespace run_folder
