# wg_bench(<name> SOURCES ... LIBS ...): a Google Benchmark binary in build/bench/.
function(wg_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  wg_require_sources("benchmark ${name}" ${ARG_SOURCES})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${WG_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} wg_source_tree benchmark::benchmark)
endfunction()

foreach(bench sim gws ik planning perception grasps)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${bench}.cmake)
endforeach()
