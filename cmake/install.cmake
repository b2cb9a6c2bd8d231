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
# The cluster recipe travels with the tree: P/share/wrenchgrasp/slurm/submit.sh finds P itself.
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/slurm/submit.sh ${PROJECT_SOURCE_DIR}/scripts/slurm/task.sh
                 ${PROJECT_SOURCE_DIR}/scripts/slurm/local_cluster.sh
        DESTINATION ${WG_DATA_DESTINATION}/slurm)
