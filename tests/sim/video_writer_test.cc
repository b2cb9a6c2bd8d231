// The video writer pipes frames to the ffmpeg program. A finished video is an H.264 MP4 that an
// independent reader (ffprobe) decodes with every frame, at its path only once Close() finished
// it. A writer destroyed by an exception (a diverging run) leaves neither a file nor a child
// process (no zombie, no hang, even with an ffmpeg that never reads). A missing or failing ffmpeg
// is an error that names the program and quotes what it printed.
#include "render/video_writer.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "common/probe_video.h"

namespace wg::render {
namespace {

namespace fs = std::filesystem;

core::Image Grey(int width, int height) {
  core::Image image;
  image.width = width;
  image.height = height;
  image.channels = 3;
  image.data.assign(size_t(width) * height * 3, 128);
  return image;
}

class VideoWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wg_video_writer_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Files left in the test's folder besides the fake programs.
  int Outputs() const {
    int n = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir_)) n += e.path().extension() != ".sh";
    return n;
  }
  // A stand-in for ffmpeg: a shell script with this body.
  std::string FakeFfmpeg(const std::string& name, const std::string& body) const {
    const fs::path path = dir_ / (name + ".sh");
    std::ofstream(path) << "#!/bin/sh\n" << body << "\n";
    fs::permissions(path, fs::perms::owner_all);
    return path.string();
  }
  fs::path dir_;
};

TEST_F(VideoWriterTest, CloseMovesAFinishedH264VideoWithEveryFrameToItsPath) {
  const fs::path path = dir_ / "out" / "v.mp4";
  {
    VideoWriter writer(path.string(), 64, 48, 10);
    for (int i = 0; i < 5; ++i) writer.Write(Grey(64, 48));
    EXPECT_FALSE(fs::exists(path));
    writer.Close();
    EXPECT_EQ(writer.frames(), 5);
  }
  ASSERT_TRUE(fs::exists(path));
  EXPECT_EQ(std::distance(fs::directory_iterator(path.parent_path()), {}), 1);
  const testing::VideoProbe probe = testing::ProbeVideo(path.string());
  ASSERT_TRUE(probe.ok) << probe.output;
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.width, 64);
  EXPECT_EQ(probe.height, 48);
  EXPECT_EQ(probe.frames, 5);
}

TEST_F(VideoWriterTest, OddSizesArePaddedToEvenAndGreyFramesAccepted) {
  const fs::path path = dir_ / "odd.mp4";
  VideoWriter writer(path.string(), 33, 17, 25);
  writer.Write(Grey(33, 17));
  core::Image grey(33, 17, 1);
  writer.Write(grey);
  EXPECT_THROW(writer.Write(Grey(32, 17)), std::runtime_error);
  writer.Close();
  const testing::VideoProbe probe = testing::ProbeVideo(path.string());
  ASSERT_TRUE(probe.ok) << probe.output;
  EXPECT_EQ(probe.width, 34);
  EXPECT_EQ(probe.height, 18);
  EXPECT_EQ(probe.frames, 2);
}

TEST_F(VideoWriterTest, AnUnfinishedVideoIsRemovedWithItsFolder) {
  try {
    VideoWriter writer((dir_ / "out" / "v.mp4").string(), 64, 48, 10);
    writer.Write(Grey(64, 48));
    throw std::runtime_error("the simulation diverged");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(Outputs(), 0);
}

TEST_F(VideoWriterTest, AnFfmpegThatNeverReadsIsKilledAndReapedWhenTheCallerThrows) {
  const fs::path pid_file = dir_ / "pid.sh";  // .sh: not counted as an output
  const std::string stuck =
      FakeFfmpeg("stuck", "echo $$ > " + pid_file.string() + "\nexec sleep 600");
  const auto start = std::chrono::steady_clock::now();
  try {
    VideoWriter writer((dir_ / "out" / "v.mp4").string(), 64, 48, 10, stuck);
    for (int i = 0; i < 50 && !fs::exists(pid_file); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    writer.Write(Grey(64, 48));  // 9 kB: fits the socket's buffer, so the write does not block
    throw std::runtime_error("the simulation diverged");
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the simulation diverged");
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  std::ifstream in(pid_file);
  pid_t pid = 0;
  ASSERT_TRUE(in >> pid) << "the fake ffmpeg did not start";
  // a zombie would still answer kill(pid, 0): only a reaped child is gone
  EXPECT_NE(::kill(pid, 0), 0);
  EXPECT_EQ(errno, ESRCH);
  EXPECT_EQ(Outputs(), 0);
}

TEST_F(VideoWriterTest, AMissingFfmpegIsNamedWithTheWayToInstallIt) {
  const std::string missing = (dir_ / "no-such-ffmpeg").string();
  try {
    VideoWriter writer((dir_ / "v.mp4").string(), 64, 48, 10, missing);
    FAIL() << "a video writer started without ffmpeg";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(missing), std::string::npos) << what;
    EXPECT_NE(what.find("ffmpeg package"), std::string::npos) << what;
  }
  EXPECT_EQ(Outputs(), 0);
}

TEST_F(VideoWriterTest, AFailingFfmpegIsQuotedAndLeavesNoVideo) {
  const std::string failing =
      FakeFfmpeg("failing", "cat > /dev/null\necho \"Unknown encoder 'libx264'\" >&2\nexit 1");
  const fs::path path = dir_ / "v.mp4";
  VideoWriter writer(path.string(), 64, 48, 10, failing);
  writer.Write(Grey(64, 48));
  try {
    writer.Close();
    FAIL() << "a failed encoding was committed";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("exited with status 1"), std::string::npos) << what;
    EXPECT_NE(what.find("Unknown encoder 'libx264'"), std::string::npos) << what;
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(VideoWriterTest, AnFfmpegThatStopsReadingFailsTheNextFrames) {
  const std::string quitter = FakeFfmpeg("quitter", "echo 'Conversion failed!' >&2\nexit 69");
  VideoWriter writer((dir_ / "v.mp4").string(), 320, 240, 10, quitter);
  try {
    for (int i = 0; i < 100; ++i) writer.Write(Grey(320, 240));  // 23 MB: more than any buffer
    FAIL() << "frames were accepted by an ffmpeg that had exited";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("exited with status 69"), std::string::npos) << what;
    EXPECT_NE(what.find("Conversion failed!"), std::string::npos) << what;
  }
  EXPECT_THROW(writer.Close(), std::runtime_error);
  EXPECT_EQ(Outputs(), 0);
}

}  // namespace
}  // namespace wg::render
