# Every scenes/*.yaml with an expect: block is a ctest test that runs `wrenchgrasp run` on it and
# checks the report. The grasp sets are made by the project itself on the first run (B_gengr
# generates what is missing): the lift-up scenario runs first as the fixture that makes the
# cuboid's set, which the scenarios on the same cuboid then share.
add_executable(scenario_check scenario_check.cc)
target_link_libraries(scenario_check PRIVATE wg_core nlohmann_json::nlohmann_json)
target_compile_options(scenario_check PRIVATE ${WG_WARNINGS})
add_dependencies(scenario_check wrenchgrasp)

set(scenario_db ${PROJECT_BINARY_DIR}/scenario_grasps)
set(scenario_out ${PROJECT_BINARY_DIR}/scenario_reports)
file(MAKE_DIRECTORY ${scenario_out})
file(GLOB scenario_files ${PROJECT_SOURCE_DIR}/scenes/*.yaml)
# hand-written scenarios beyond the shipped ones, on the shipped box (they share its grasp set)
list(APPEND scenario_files ${CMAKE_CURRENT_SOURCE_DIR}/in_hand_single_tag.yaml)
foreach(file ${scenario_files})
  file(READ ${file} text)
  if(NOT text MATCHES "\nexpect:")
    continue()
  endif()
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME scenario_${name}
           COMMAND scenario_check $<TARGET_FILE:wrenchgrasp> ${file} ${scenario_db} ${scenario_out}/${name}.json
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario_${name} PROPERTIES LABELS scenario TIMEOUT 300)
  if(name STREQUAL "lift_up")
    set_tests_properties(scenario_${name} PROPERTIES FIXTURES_SETUP box_grasps)
  else()
    set_tests_properties(scenario_${name} PROPERTIES FIXTURES_REQUIRED box_grasps)
  endif()
endforeach()

# Determinism: two runs of a scenario give identical reports once wall-clock fields are set aside.
add_executable(report_compare report_compare.cc)
target_link_libraries(report_compare PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(report_compare PRIVATE ${WG_WARNINGS})
foreach(name lift_up lift_up_push)
  add_test(NAME determinism_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.sh $<TARGET_FILE:wrenchgrasp>
                   $<TARGET_FILE:report_compare> ${PROJECT_SOURCE_DIR}/scenes/${name}.yaml
                   ${scenario_db} ${scenario_out}/determinism_${name}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(determinism_${name} PROPERTIES LABELS scenario TIMEOUT 300
                       FIXTURES_REQUIRED box_grasps)
endforeach()
