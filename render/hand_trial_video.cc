#include "render/hand_trial_video.h"

#include <cstdio>

#include "render/video_recorder.h"
#include "sim/scene_composer.h"

namespace wg::render {

HandTrialVideo::HandTrialVideo(std::string path, std::string caption, int width, int height,
                               double fps)
    : path_(std::move(path)),
      caption_(std::move(caption)),
      width_(width),
      height_(height),
      fps_(fps) {}

HandTrialVideo::~HandTrialVideo() = default;
HandTrialVideo::HandTrialVideo(HandTrialVideo&&) noexcept = default;

void HandTrialVideo::operator()(sim::HandSimulation& hs) {
  if (!recorder_) {
    VideoStyle style;
    style.forces = true;
    recorder_ = std::make_unique<VideoRecorder>(hs.model_for_drawing(), path_, sim::kTrialCamera,
                                                width_, height_, fps_, style);
    X_EO0_ = hs.HandPose().inverse() * hs.ObjectPose();
  }
  if (!recorder_->Due(hs.time())) return;
  const core::PoseError e = core::ComparePoses(X_EO0_, hs.HandPose().inverse() * hs.ObjectPose());
  char text[256];
  std::snprintf(text, sizeof(text),
                "%s\nt %.2f s  object in hand moved %.1f mm %.1f deg  applied %.1f N",
                caption_.c_str(), hs.time(), 1000 * e.position, e.rotation * 180 / M_PI,
                hs.AppliedObjectForce().norm());
  const TactilePressures pressure = hs.tactile().pressure;
  recorder_->Record(hs.data(), hs.time(), text, &pressure);
}

void HandTrialVideo::Close() {
  if (recorder_) recorder_->Close();
}

int HandTrialVideo::frames() const { return recorder_ ? recorder_->frames() : 0; }

}  // namespace wg::render
