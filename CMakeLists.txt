cmake_minimum_required(VERSION 3.20)
project(dsmcl VERSION 0.1.0 LANGUAGES C CXX)

# One library per top-level folder; target_link_libraries below each folder is
# the dependency graph of DESIGN.md (world <- localization, cameras <- sim <- scenarios <- tools).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# Asserts catch programmer errors and stay on in RelWithDebInfo (STYLE.md).
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")

option(DSMCL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DSMCL_BUILD_TESTS "Build unit tests, scenario tests and benchmarks" ON)
# libFuzzer targets (tests/fuzz/, README "Fuzzing"): clang only, its own build
# folder (tests/fuzz/run.sh makes build-fuzz/); everything is compiled with
# coverage, ASan and UBSan, and the normal tests are not built.
option(DSMCL_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Same numbers bit for bit: no fused multiply-add contraction, no -march=native.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(DSMCL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DSMCL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DSMCL_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++ (tests/fuzz/run.sh does)")
  endif()
  # Undefined behaviour aborts (a finding), as a crash does.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  set(DSMCL_BUILD_TESTS OFF)
endif()

find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d ml)
find_package(box2d 2.4 CONFIG REQUIRED)
find_package(Ceres 2.1 CONFIG REQUIRED)  # the calibration's joint refinement (cameras/)
find_package(PNG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
if(TARGET yaml-cpp::yaml-cpp)
  set(DSMCL_YAML yaml-cpp::yaml-cpp)
else()
  set(DSMCL_YAML yaml-cpp)
endif()

# DSMCL_COMPONENTS limits the build to some folders (a developer working on
# one library need not build another's work in progress); default: all.
set(DSMCL_COMPONENTS "localization;cameras;sim;scenarios;tools" CACHE STRING "Folders to build besides world")
add_subdirectory(world)
# The run folder's schema (scenarios/run_folder): world only, used by
# scenarios, tools/experiments and the tests alike.
add_subdirectory(scenarios/run_folder)
foreach(dir localization cameras sim scenarios tools)
  if(${dir} IN_LIST DSMCL_COMPONENTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(DSMCL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(DSMCL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
