# Manipulation planning of the default scenario end to end, and its parts.
wg_bench(planning_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/planning_bench.cc LIBS wg_planning)
