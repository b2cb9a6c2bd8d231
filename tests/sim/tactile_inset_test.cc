// The run video's overlays: the tactile inset draws a known pattern inside its corner and nothing
// outside it, MuJoCo's arrow for an applied force appears when asked for, and a video recorded
// with both still opens and reads back at its size (ffprobe).
#include "render/tactile_inset.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "common/probe_video.h"
#include "core/scenario.h"
#include "render/scene_renderer.h"
#include "render/video_recorder.h"
#include "sim/simulation.h"

namespace wg::render {
namespace {

core::Image Grey(int width, int height) {
  core::Image image(width, height, 3);
  image.data.assign(image.data.size(), 128);
  return image;
}

bool Inside(const InsetRect& r, int x, int y) {
  return x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height;
}

// Pixels inside / outside the inset that differ between two frames.
std::pair<int, int> Differences(const core::Image& a, const core::Image& b, const InsetRect& r) {
  int inside = 0, outside = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const bool differs = std::memcmp(a.Row(y) + 3 * x, b.Row(y) + 3 * x, 3) != 0;
      (Inside(r, x, y) ? inside : outside) += differs;
    }
  return {inside, outside};
}

TEST(TactileInset, ALoadedPadChangesTheInsetAndNothingElse) {
  const InsetRect r = TactileInsetRect(640, 480);
  ASSERT_FALSE(r.empty());
  EXPECT_GE(r.x, 0);
  EXPECT_GE(r.y, 0);
  EXPECT_LE(r.x + r.width, 640);
  EXPECT_LE(r.y + r.height, 480);
  EXPECT_GT(r.x, 320);  // the bottom-right corner
  EXPECT_GT(r.y, 240);

  core::Image zero = Grey(640, 480), loaded = Grey(640, 480);
  const core::Image plain = Grey(640, 480);
  DrawTactileInset(zero, TactilePressures::Zero());
  TactilePressures p = TactilePressures::Zero();
  for (int c = 0; c < sim::kCellsPerPad; ++c) p(2 * sim::kCellsPerPad + c) = 8.0;  // F2
  DrawTactileInset(loaded, p);
  // the all-zero inset is drawn (its panel and cells), inside the rectangle only
  const auto [drawn, outside] = Differences(plain, zero, r);
  EXPECT_GT(drawn, r.width * r.height / 2);
  EXPECT_EQ(outside, 0);
  // a loaded pad colours its cells: F2's 24 cells of at least 8 x 8 px less their border
  const auto [changed, elsewhere] = Differences(zero, loaded, r);
  EXPECT_GE(changed, 24 * 7 * 7);
  EXPECT_EQ(elsewhere, 0);
  // too small a frame gets no inset
  EXPECT_TRUE(TactileInsetRect(64, 48).empty());
}

TEST(VideoOverlays, AppliedForceArrowAndTactileInsetReachAVideoThatOpens) {
  namespace fs = std::filesystem;
  const core::Scenario s = core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  sim::Simulation sim(s);
  const fs::path dir = fs::temp_directory_path() / ("wg_overlay_test_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string path = (dir / "v.mp4").string();
  VideoStyle style;
  style.forces = true;
  VideoRecorder video(sim.mutable_model(), path, "video_cam", 320, 240, 10, style);
  TactilePressures pressure = TactilePressures::Zero();
  ASSERT_TRUE(video.Record(sim.data(), 0.0, "no push", &pressure));
  const core::Image without = video.last_frame();
  // a 40 N push on the box: MuJoCo draws it as an arrow from the box's centre of mass
  sim.SetObjectExternalWrench("box", (core::Wrench() << 0, 40, 0, 0, 0, 0).finished());
  EXPECT_NEAR(sim.ObjectExternalWrench("box")(1), 40, 0);
  pressure.head<sim::kCellsPerPad>().setConstant(10.0);  // the palm
  ASSERT_TRUE(video.Record(sim.data(), 0.1, "push", &pressure));
  const core::Image with = video.last_frame();
  const InsetRect r = TactileInsetRect(320, 240);
  const auto [inset, scene] = Differences(without, with, r);
  EXPECT_GT(inset, 0);   // the palm's cells
  EXPECT_GT(scene, 50);  // the arrow (the overlay text differs too, but only in the top left)
  video.Close();
  EXPECT_EQ(video.frames(), 2);

  const testing::VideoProbe probe = testing::ProbeVideo(path);
  ASSERT_TRUE(probe.ok) << probe.output;
  EXPECT_EQ(probe.width, 320);
  EXPECT_EQ(probe.height, 240);
  EXPECT_EQ(probe.frames, 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wg::render
