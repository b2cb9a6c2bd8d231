# Pure perception tests (no MuJoCo): synthetic tag images, frame conversions, fusion and outliers.
wg_test(perception_test SOURCES fusion_test.cc gray_image_test.cc synthetic_tag_test.cc
        pose_information_test.cc
        LIBS wg_perception apriltag::apriltag-utils LABELS perception)
# r_cam and B_env on offscreen MuJoCo renders of the workcell.
wg_test(perception_render_test SOURCES render_test.cc LIBS wg_render wg_perception LABELS perception)
# The perceive command line.
wg_test(perceive_cli_test SOURCES perceive_cli_test.cc LIBS nlohmann_json::nlohmann_json LABELS perception)
target_compile_definitions(perceive_cli_test PRIVATE WG_BINARY="$<TARGET_FILE:wrenchgrasp>")
add_dependencies(perceive_cli_test wrenchgrasp)
