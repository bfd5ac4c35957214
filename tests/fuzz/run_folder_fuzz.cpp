// Fuzz target: the run folder's readers (scenarios/run_folder): the same
// bytes as summary.json, timing.json, metrics.csv and events.csv, each read
// by its reader (the JSON reader, the CSV records with quotes across lines,
// the numbers).

#include "fuzz_input.h"
#include "run_folder/events_csv.h"
#include "run_folder/metrics_csv.h"
#include "run_folder/summary_json.h"
#include "run_folder/timing_json.h"
#include "world/input_error.h"

int fuzz_run_folder(const std::uint8_t* data, std::size_t size) {
  static const fuzz::ScratchDir dir("run_folder");
  const std::string bytes = fuzz::bytes_of(data, size);
  const auto read = [](auto&& reader) {
    try {
      reader();
    } catch (const world::InputError&) {
    }
  };
  const std::string summary = dir.write("summary.json", bytes);
  read([&] { run_folder::read_summary_json(summary); });
  run_folder::summary_complete(summary);
  const std::string timing = dir.write("timing.json", bytes);
  read([&] { run_folder::read_timing_json(timing); });
  const std::string metrics = dir.write("metrics.csv", bytes);
  read([&] { run_folder::read_metrics_csv(metrics); });
  const std::string events = dir.write("events.csv", bytes);
  read([&] { run_folder::read_events_csv(events); });
  return 0;
}
DSMCL_FUZZ_ENTRY(fuzz_run_folder)
