// A video of a hand-only trial (sim/bench_trial.h): the task scene's trial camera, the contact
// forces and the wrench applied to the object drawn as MuJoCo's arrows, the four tactile pads as an
// inset and a caption with the time, the object-to-hand drift and the applied force. Pass it as the
// trial's observer; Close() finishes the file (an unclosed video is removed, as VideoWriter does).
#pragma once

#include <memory>
#include <string>

#include "core/pose.h"
#include "sim/hand_simulation.h"

namespace wg::render {

class VideoRecorder;

class HandTrialVideo {
 public:
  HandTrialVideo(std::string path, std::string caption, int width = 640, int height = 480,
                 double fps = 30);
  ~HandTrialVideo();
  HandTrialVideo(HandTrialVideo&&) noexcept;
  void operator()(sim::HandSimulation& hs);
  void Close();
  int frames() const;

 private:
  std::string path_, caption_;
  int width_, height_;
  double fps_;
  std::unique_ptr<VideoRecorder> recorder_;  // made on the first step, when the model is known
  core::Pose X_EO0_ = core::Pose::Identity();
};

}  // namespace wg::render
