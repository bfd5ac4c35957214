find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers (matchers such as PoseNear).
add_library(test_common INTERFACE)
target_include_directories(test_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_compile_definitions(test_common INTERFACE
  DSMCL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DSMCL_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

# Whole runs and real logs (labels scenario and slow): 10 min each, an hour
# in a sanitizer build (PaperOffice.* took 28 min there, 5 normally).
if(DSMCL_SANITIZE)
  set(DSMCL_RUN_TEST_TIMEOUT 3600)
else()
  set(DSMCL_RUN_TEST_TIMEOUT 600)
endif()

# One test folder per library, each added when it exists (sim_logs: the
# real-log players, the sim_logs library in sim/logs/, built with sim/).
foreach(dir world localization cameras sim sim_logs scenarios tools)
  string(REPLACE "_logs" "" component ${dir})
  if((dir STREQUAL "world" OR component IN_LIST DSMCL_COMPONENTS) AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# The golden-run hashes (the dsmcl command on every shipped scenario and log),
# and the oracle replays (reference libraries from npm, label node).
if("tools" IN_LIST DSMCL_COMPONENTS)
  add_subdirectory(golden)
  add_subdirectory(oracles)
endif()
# The fuzz targets on their committed corpus and regressions (fuzz/CMakeLists.txt).
if("scenarios" IN_LIST DSMCL_COMPONENTS)
  add_subdirectory(fuzz)
endif()
# Benchmarks: each folder's bench sources are listed in tests/bench/<folder>.cmake.
# Not in a sanitizer build: its timings mean nothing, and the sanitizer pass
# (tools/test_sanitized.sh, run by .ci/run) is shorter without them.
if(NOT DSMCL_SANITIZE)
  find_package(benchmark REQUIRED)
  foreach(dir localization cameras sim scenarios)
    if(dir IN_LIST DSMCL_COMPONENTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/${dir}.cmake)
      include(${CMAKE_CURRENT_SOURCE_DIR}/bench/${dir}.cmake)
    endif()
  endforeach()
endif()
