# r_cam timing (render, detection at two decimations) and B_env localisation error over a sweep.
wg_bench(perception_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/perception_bench.cc
         LIBS wg_render wg_perception wg_sim)
