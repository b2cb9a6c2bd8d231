# IK benchmarks: analytic LWR IK vs KDL's numerical NR_JL (liborocos-kdl-dev ships no CMake target).
find_package(orocos_kdl REQUIRED)
wg_bench(ik_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ik_bench.cc
         LIBS wg_planning wg_robot ${orocos_kdl_LIBRARIES})
target_include_directories(ik_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
