# wg_test(<name> SOURCES ... LIBS ... [LABELS ...] [PROPERTIES ...]): one gtest binary, its tests
# discovered into ctest with these labels and further test properties.
# Tests run from the source tree so that relative paths to models/ and scenes/ work.
function(wg_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS;PROPERTIES" ${ARGN})
  wg_require_sources("test ${name}" ${ARG_SOURCES})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${WG_WARNINGS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} wg_source_tree GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 120
                       PROPERTIES LABELS "${ARG_LABELS}" ${ARG_PROPERTIES})
endfunction()

foreach(dir core image_io robot grasp planning perception sim agent episode app scenarios variants agent_variants plot
        benchmark grasp_bench install slurm)
  add_subdirectory(${dir})
endforeach()

# Every C++ source matches .clang-format (clang-format --dry-run -Werror).
add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
set_tests_properties(format_check PROPERTIES LABELS format)

# Deleting a listed source, test or benchmark is a configure error that names it.
add_test(NAME build_missing_source COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build/missing_source_test.sh
                                           ${PROJECT_SOURCE_DIR})
set_tests_properties(build_missing_source PROPERTIES LABELS build TIMEOUT 300)

# Hardening: the input readers under libFuzzer (10 s a harness), the unit tests under ASan+UBSan.
# Each builds its own instrumented tree below build/ with both cores, then runs on one (the
# harnesses and the test programs one after the other). Declared as one processor each, so that
# ctest runs other tests beside those single-threaded phases instead of leaving a core idle
# (about 2.5 minutes of the suite); while they build, the cores are shared, not idle.
add_test(NAME fuzz_readers COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh 10)
add_test(NAME sanitizer_unit_tests COMMAND ${PROJECT_SOURCE_DIR}/scripts/sanitize.sh)
set_tests_properties(fuzz_readers sanitizer_unit_tests PROPERTIES LABELS hardening PROCESSORS 1
                     TIMEOUT 2400 ENVIRONMENT "WG_FUZZ_BUILD=${PROJECT_BINARY_DIR}/fuzz;WG_ASAN_BUILD=${PROJECT_BINARY_DIR}/asan")

# The repository stands alone: no file points to documents outside it.
add_test(NAME build_standalone COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build/standalone_test.sh
                                       ${PROJECT_SOURCE_DIR})
set_tests_properties(build_standalone PROPERTIES LABELS build)
