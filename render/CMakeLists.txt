# OSMesa only, never glvnd's libGL (which would dispatch GL calls to no current context, because the
# offscreen context is made by OSMesa, not by GLX or EGL). OSMesa is not linked but opened on the
# first GL context (gl_context.cc), so that commands which render nothing do not load libLLVM: its
# headers only, and libdl.
wg_module(render
  SOURCES gl_context.cc scene_renderer.cc video_writer.cc video_recorder.cc camera_receptor.cc
          grasp_quality_plot.cc tactile_inset.cc hand_trial_video.cc textures.cc
  DEPS wg_sim wg_perception wg_core mujoco::mujoco ${CMAKE_DL_LIBS}
       opencv_core opencv_imgproc wg_image_io)
target_include_directories(wg_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
