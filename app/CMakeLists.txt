set(app_sources main.cc flags.cc progress.cc cmd_grasps.cc cmd_gws.cc cmd_ik.cc cmd_perceive.cc
    cmd_plan.cc cmd_render.cc cmd_run.cc cmd_sim.cc cmd_scenarios.cc cmd_bench.cc
    cmd_bench_grasps.cc)
wg_require_sources("wrenchgrasp" ${app_sources})
add_executable(wrenchgrasp ${app_sources})
target_compile_options(wrenchgrasp PRIVATE ${WG_WARNINGS})
set_target_properties(wrenchgrasp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
include(${CMAKE_CURRENT_SOURCE_DIR}/libs.cmake)
