// Writes RGB frames to an H.264 MP4 by piping them, raw, to the ffmpeg program (Debian's ffmpeg
// package): the process links none of ffmpeg's libraries, so commands that write no video do not
// load them at start-up.
#pragma once

#include <memory>
#include <string>

#include "core/image.h"

namespace wg::render {

// The ffmpeg program: $WRENCHGRASP_FFMPEG when set, else `ffmpeg` looked up in PATH.
std::string FfmpegProgram();

// One ffmpeg child per video. It encodes into a temporary sibling of `path`
// (core/atomic_file.h) that Close() moves onto `path` once ffmpeg has exited with status 0: a run
// that ends in an exception, e.g. a diverging simulation, leaves no truncated video behind. The
// child's stderr goes to an anonymous file and is quoted in the errors. H.264 in yuv420p needs even
// sizes: an odd width or height is padded by one black column or row.
class VideoWriter {
 public:
  // Starts `ffmpeg` (making `path`'s folder); throws core::InputError when `path` cannot be
  // written and std::runtime_error naming the program when it cannot be started (not installed).
  VideoWriter(const std::string& path, int width, int height, double fps,
              const std::string& ffmpeg = FfmpegProgram());
  // Unless Close() finished the video: kills and reaps ffmpeg and removes the unfinished file.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  // Sends one frame (width x height, RGB or grey). Throws std::runtime_error when the size differs
  // or ffmpeg has stopped reading (its stderr quoted).
  void Write(const core::Image& frame);
  // Ends the stream, waits for ffmpeg and moves the file to `path`. Throws std::runtime_error,
  // quoting ffmpeg's stderr, when ffmpeg failed (the unfinished file is removed then).
  void Close();
  int frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int frames_ = 0;
};

}  // namespace wg::render
