cmake_minimum_required(VERSION 3.18)
project(wrenchgrasp VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WG_BUILD_TESTS "Build the tests" ON)
option(WG_BUILD_BENCH "Build the benchmarks" ON)
option(WG_FUZZ "Build the libFuzzer harnesses, everything with ASan and UBSan (clang only)" OFF)
set(WG_SANITIZE "" CACHE STRING "Sanitizers for the whole build, e.g. address,undefined")
if(WG_FUZZ)
  set(WG_SANITIZE "address,undefined")
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(WG_SANITIZE)
  add_compile_options(-fsanitize=${WG_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${WG_SANITIZE})
endif()

# Every dependency is a Debian 12 package; scripts/setup.sh installs them.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco 2.2 REQUIRED CONFIG)
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(urdfdom REQUIRED)
# OpenCV for drawing (imgproc) and pose (calib3d) only: images go through libpng (src/image_io),
# videos through the ffmpeg program (render/video_writer.h), so start-up loads no codec library.
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
find_package(PNG REQUIRED)
find_package(apriltag REQUIRED)
find_package(Qhull REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# PLplot (Debian libplplot-dev; PNG through plplot-driver-cairo) for src/plot.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)

# Warnings for project code only (third-party headers come in as SYSTEM).
set(WG_WARNINGS -Wall -Wextra)
# The binary finds models/ and scenes/ relative to itself (src/core/data_dir.h): installed, in
# ../share/wrenchgrasp; in a build tree, in the source folder this marker names. Only tests and
# benchmarks see the source folder at compile time (wg_source_tree), the libraries never do.
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/wrenchgrasp-data-dir CONTENT "${PROJECT_SOURCE_DIR}\n")
add_library(wg_source_tree INTERFACE)
target_compile_definitions(wg_source_tree INTERFACE WG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# wg_require_sources(<what> <file>...): a listed source that is missing is a configure error, so
# that deleting a file can never silently drop code or a test from the build.
function(wg_require_sources what)
  foreach(src ${ARGN})
    get_filename_component(path ${src} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    if(NOT EXISTS ${path})
      message(FATAL_ERROR "${what}: source ${path} is missing")
    endif()
  endforeach()
endfunction()

# One library per module (docs/architecture.md). Only sim and render link MuJoCo.
function(wg_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  wg_require_sources("module ${name}" ${ARG_SOURCES})
  add_library(wg_${name} STATIC ${ARG_SOURCES})
  target_include_directories(wg_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_compile_options(wg_${name} PRIVATE ${WG_WARNINGS})
  target_link_libraries(wg_${name} PUBLIC ${ARG_DEPS})
endfunction()

foreach(module core image_io robot grasp planning perception sim agent episode variants plot
       benchmark grasp_bench)
  add_subdirectory(src/${module})
endforeach()
add_subdirectory(render)
add_subdirectory(app)
include(cmake/install.cmake)

if(WG_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(WG_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(WG_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
