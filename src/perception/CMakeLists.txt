# AprilTag detection, tag pose and marker-set -> object pose fusion. No MuJoCo.
wg_module(perception
  SOURCES gray_image.cc tag_detector.cc marker_pose.cc image_noise.cc environment_model.cc
          pose_information.cc
  DEPS wg_core apriltag::apriltag opencv_core opencv_imgproc opencv_calib3d)
