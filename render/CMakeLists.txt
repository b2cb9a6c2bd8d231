# OSMesa only: linking glvnd's libGL would dispatch GL calls to no current context, because the
# offscreen context is made by OSMesa, not by GLX or EGL.
wg_module(render
  SOURCES gl_context.cc scene_renderer.cc video_writer.cc video_recorder.cc plot.cc camera_receptor.cc
          grasp_quality_plot.cc tool_force_plot.cc tactile_inset.cc
  DEPS wg_sim wg_perception wg_core mujoco::mujoco PkgConfig::OSMESA
       opencv_core opencv_imgproc wg_image_io
       # render/plot.cc alone still writes with cv::imwrite; drop imgcodecs when it goes
       opencv_imgcodecs)
