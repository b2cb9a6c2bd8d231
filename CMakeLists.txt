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

# Every dependency is a Debian 12 package; scripts/setup.sh installs them.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco 2.2 REQUIRED CONFIG)
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(apriltag REQUIRED)
find_package(Qhull REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Warnings for project code only (third-party headers come in as SYSTEM).
set(WG_WARNINGS -Wall -Wextra)
# Where models/ and scenes/ live; tests and the binary's defaults resolve relative paths here.
set(WG_SOURCE_DIR ${PROJECT_SOURCE_DIR})

# wg_require_sources(<what> <file>...): a listed source that is missing is a configure error, so
# that deleting a file can never silently drop code or a test from the build.
function(wg_require_sources what)
  foreach(src ${ARGN})
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${src})
      message(FATAL_ERROR "${what}: source ${CMAKE_CURRENT_SOURCE_DIR}/${src} is missing")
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
  target_compile_definitions(wg_${name} PUBLIC WG_SOURCE_DIR="${WG_SOURCE_DIR}")
endfunction()

foreach(module core robot grasp planning perception sim agent)
  add_subdirectory(src/${module})
endforeach()
add_subdirectory(render)
add_subdirectory(app)

if(WG_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(WG_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
