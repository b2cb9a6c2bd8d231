# OSMesa only: linking glvnd's libGL would dispatch GL calls to no current context, because the
# offscreen context is made by OSMesa, not by GLX or EGL.
wg_module(render
  SOURCES gl_context.cc scene_renderer.cc video_writer.cc video_recorder.cc camera_receptor.cc
          grasp_quality_plot.cc tactile_inset.cc
  DEPS wg_sim wg_perception wg_core mujoco::mujoco PkgConfig::OSMESA
       opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
