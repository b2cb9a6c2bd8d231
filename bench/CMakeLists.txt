# wg_bench(<name> SOURCES ... LIBS ...): a Google Benchmark binary in build/bench/.
function(wg_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${WG_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
endfunction()

file(GLOB bench_cmake ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${bench_cmake})
  include(${f})
endforeach()
