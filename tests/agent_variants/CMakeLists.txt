# The agent on scenarios nobody tuned it for: fixed-seed variants made by `scenarios vary` (the
# fixture variants_setup.sh), each a test that runs `wrenchgrasp run` and checks its expect:
# block (success and held for the six task families, failure and held: false for the deliberate
# losses). The variants' names follow from `scenarios vary`: family i mod 4, index i.
set(variants_out ${PROJECT_BINARY_DIR}/variants)
set(variants_db ${PROJECT_BINARY_DIR}/variants_grasps)
add_test(NAME variants_setup
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/variants_setup.sh $<TARGET_FILE:wrenchgrasp>
                 ${PROJECT_SOURCE_DIR} ${variants_out} ${variants_db})
set_tests_properties(variants_setup PROPERTIES LABELS variants FIXTURES_SETUP variants TIMEOUT 600
                     PROCESSORS 2)
set(families lift rotate_x rotate_y push)
foreach(i RANGE 0 11)
  math(EXPR f "${i} % 4")
  list(GET families ${f} family)
  string(LENGTH "${i}" n)
  set(name ${family}_000${i})
  if(n EQUAL 2)
    set(name ${family}_00${i})
  endif()
  list(APPEND variant_files succeed/${name})
endforeach()
list(APPEND variant_files more/rotate_z_0000 more/carry_0001 fail/slippery_0000 fail/heavy_0001 fail/pull_0002 regress/push_0187
     regress/rotate_x_0009_small regress/rotate_y_0008_regrasp regress/rotate_x_0020_precise)
foreach(file ${variant_files})
  string(REPLACE "/" "_" test ${file})
  add_test(NAME variant_${test}
           COMMAND scenario_check $<TARGET_FILE:wrenchgrasp> ${variants_out}/${file}.yaml
                   ${variants_db} ${variants_out}/reports/${test}.json)
  set_tests_properties(variant_${test} PROPERTIES LABELS variants FIXTURES_REQUIRED variants
                       TIMEOUT 300)
endforeach()
