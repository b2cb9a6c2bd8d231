# The installed tree runs on its own (see install_test.sh): it needs the box's grasp set that the
# scenario tests make (fixture box_grasps).
add_test(NAME install_relocatable
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_BINARY_DIR}/scenario_grasps)
set_tests_properties(install_relocatable PROPERTIES LABELS install TIMEOUT 300
                     FIXTURES_REQUIRED box_grasps)
