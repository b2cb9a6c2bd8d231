// Writes RGB frames to an H.264 MP4 (OpenCV's FFmpeg backend; MPEG-4 Part 2 when H.264 is absent).
#pragma once

#include <memory>
#include <string>

#include "core/image.h"

namespace wg::render {

// The stream is encoded into a temporary sibling of `path` (core/atomic_file.h) and appears at
// `path` only when Close() finishes it: a run that ends in an exception, e.g. a diverging
// simulation, leaves no truncated video behind.
class VideoWriter {
 public:
  // Opens the stream (making `path`'s folder); throws core::InputError when `path` cannot be
  // written and std::runtime_error when no encoder can write it.
  VideoWriter(const std::string& path, int width, int height, double fps);
  // Removes the unfinished video unless Close() finished it.
  ~VideoWriter();
  void Write(const core::Image& frame);
  // Finishes the file and moves it to `path`.
  void Close();
  int frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int frames_ = 0;
};

// Writes an image as PNG (folder made, the file appearing whole); throws core::InputError when the
// path cannot be written and std::runtime_error when encoding fails.
void WritePng(const core::Image& image, const std::string& path);

}  // namespace wg::render
