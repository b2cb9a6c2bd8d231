wg_module(sim
  SOURCES mujoco_handle.cc tag_image.cc scene_composer.cc barrett_hand.cc tactile.cc arm_controller.cc
          simulation.cc hand_simulation.cc agent_hardware.cc grasp_benchmark.cc grasp_generator.cc
          trial_steps.cc task_trial.cc bench_trial.cc
  DEPS wg_core wg_agent_hardware wg_grasp mujoco::mujoco apriltag::apriltag apriltag::apriltag-utils tinyxml2 wg_image_io)
