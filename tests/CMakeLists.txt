# wg_test(<name> SOURCES ... LIBS ... [LABELS ...]): one gtest binary, its tests discovered into ctest.
# Tests run from the source tree so that relative paths to models/ and scenes/ work.
function(wg_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  wg_require_sources("test ${name}" ${ARG_SOURCES})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${WG_WARNINGS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 120
                       PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

foreach(dir core robot grasp planning perception sim agent app scenarios)
  add_subdirectory(${dir})
endforeach()
