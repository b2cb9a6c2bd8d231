# `cmake --install build --prefix P` lays out P/bin/wrenchgrasp and P/share/wrenchgrasp/{models,
# scenes,bench/suites}: the binary finds its data in ../share/wrenchgrasp (src/core/data_dir.h), so
# the tree can be copied or moved anywhere, e.g. to a cluster's shared folder.
set(WG_DATA_DESTINATION share/wrenchgrasp)
install(TARGETS wrenchgrasp RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/scenes
        DESTINATION ${WG_DATA_DESTINATION})
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/suites)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/bench/suites DESTINATION ${WG_DATA_DESTINATION}/bench)
endif()
