// Writes RGB frames to an H.264 MP4 (OpenCV's FFmpeg backend; MPEG-4 Part 2 when H.264 is absent).
#pragma once

#include <memory>
#include <string>

#include "core/image.h"

namespace wg::render {

class VideoWriter {
 public:
  // Opens `path` (its folder is created); throws std::runtime_error when no encoder can write it.
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();
  void Write(const core::Image& frame);
  // Finishes the file (also done by the destructor).
  void Close();
  int frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int frames_ = 0;
};

// Writes an image as PNG (folder created); throws std::runtime_error on failure.
void WritePng(const core::Image& image, const std::string& path);

}  // namespace wg::render
