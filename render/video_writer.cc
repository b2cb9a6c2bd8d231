#include "render/video_writer.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "core/atomic_file.h"

namespace wg::render {
namespace {
cv::Mat ToBgr(const core::Image& image) {
  cv::Mat mat(image.height, image.width, image.channels == 1 ? CV_8UC1 : CV_8UC3,
              const_cast<std::uint8_t*>(image.data.data()));
  cv::Mat bgr;
  cv::cvtColor(mat, bgr, image.channels == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_RGB2BGR);
  return bgr;
}
}  // namespace

struct VideoWriter::Impl {
  explicit Impl(const std::string& path) : file(path, "--video") {}
  core::AtomicFile file;
  cv::VideoWriter writer;
  int width, height;
};

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : impl_(std::make_unique<Impl>(path)) {
  impl_->width = width;
  impl_->height = height;
  const std::string& temp = impl_->file.temp_path();
  for (const char* fourcc : {"avc1", "mp4v"}) {
    if (impl_->writer.open(temp, cv::CAP_FFMPEG,
                           cv::VideoWriter::fourcc(fourcc[0], fourcc[1], fourcc[2], fourcc[3]), fps,
                           cv::Size(width, height)))
      return;
  }
  throw std::runtime_error("cannot open a video encoder for " + path);
}

VideoWriter::~VideoWriter() {
  if (impl_->writer.isOpened()) impl_->writer.release();
  // impl_->file removes the temporary video unless Close() committed it
}

void VideoWriter::Write(const core::Image& frame) {
  if (frame.width != impl_->width || frame.height != impl_->height)
    throw std::runtime_error("video frame size differs from the stream's");
  impl_->writer.write(ToBgr(frame));
  ++frames_;
}

void VideoWriter::Close() {
  if (impl_->file.committed()) return;
  if (impl_->writer.isOpened()) impl_->writer.release();
  impl_->file.Commit();
}

void WritePng(const core::Image& image, const std::string& path) {
  core::AtomicFile file(path, "image");
  if (!cv::imwrite(file.temp_path(), ToBgr(image)))
    throw std::runtime_error("cannot write image " + path);
  file.Commit();
}

}  // namespace wg::render
