// A video appears at its path only when Close() finished it: a writer destroyed by an exception
// (a diverging run) removes the unfinished file, so no truncated video is left behind.
#include "render/video_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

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
  bool Empty() const { return fs::is_empty(dir_); }
  fs::path dir_;
};

TEST_F(VideoWriterTest, CloseMovesTheFinishedVideoToItsPath) {
  const fs::path path = dir_ / "out" / "v.mp4";
  {
    VideoWriter writer(path.string(), 64, 48, 10);
    for (int i = 0; i < 5; ++i) writer.Write(Grey(64, 48));
    EXPECT_FALSE(fs::exists(path));
    writer.Close();
    EXPECT_EQ(writer.frames(), 5);
  }
  ASSERT_TRUE(fs::exists(path));
  EXPECT_GT(fs::file_size(path), 0u);
  EXPECT_EQ(std::distance(fs::directory_iterator(path.parent_path()), {}), 1);
}

TEST_F(VideoWriterTest, AnUnfinishedVideoIsRemovedWithItsFolder) {
  try {
    VideoWriter writer((dir_ / "out" / "v.mp4").string(), 64, 48, 10);
    writer.Write(Grey(64, 48));
    throw std::runtime_error("the simulation diverged");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(Empty());
}

TEST_F(VideoWriterTest, PngsAppearWhole) {
  const fs::path path = dir_ / "image.png";
  WritePng(Grey(8, 8), path.string());
  EXPECT_TRUE(fs::exists(path));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 1);
}

}  // namespace
}  // namespace wg::render
