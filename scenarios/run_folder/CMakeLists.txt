# The schema of the run folder's files (DESIGN.md "Run folder"): one writer
# and one reader each for summary.json, timing.json, metrics.csv and
# events.csv, the trajectories' line, the files' names. Links world only, so
# that the recorder, tools/experiments, the tools and the tests share them
# without linking a simulator.
add_library(run_folder
  src/text.cpp
  src/csv_reader.cpp
  src/json_reader.cpp
  src/profile_json.cpp
  src/metrics_csv.cpp
  src/events_csv.cpp
  src/summary_json.cpp
  src/timing_json.cpp
  src/trajectory_tum.cpp
)
target_include_directories(run_folder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(run_folder PUBLIC world)
