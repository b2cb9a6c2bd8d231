add_library(wg_render STATIC gl_context.cc scene_renderer.cc video_writer.cc video_recorder.cc plot.cc camera_receptor.cc)
target_include_directories(wg_render PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_compile_options(wg_render PRIVATE ${WG_WARNINGS})
# OSMesa only: linking glvnd's libGL would dispatch GL calls to no context (toolchain.md)
target_link_libraries(wg_render PUBLIC wg_sim wg_perception wg_core mujoco::mujoco PkgConfig::OSMESA
                      opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
