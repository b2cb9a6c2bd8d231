#include "render/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "core/atomic_file.h"

extern char** environ;

namespace wg::render {
namespace {

constexpr double kPatienceAfterFailure = 5;  // [s] for an ffmpeg that stopped reading to exit
constexpr std::size_t kQuotedStderr = 2000;  // the last characters of ffmpeg's stderr in an error

std::string Errno(const std::string& what) { return what + ": " + std::strerror(errno); }

// ffmpeg's command line: raw frames on stdin, H.264 MP4 (yuv420p, even sizes) to `out`.
std::vector<std::string> FfmpegArguments(const std::string& ffmpeg, int width, int height,
                                         double fps, const std::string& out) {
  char size[32], rate[32];
  std::snprintf(size, sizeof(size), "%dx%d", width, height);
  std::snprintf(rate, sizeof(rate), "%.9g", fps);
  return {ffmpeg,      "-hide_banner",
          "-nostats",  "-loglevel",
          "error",     "-f",
          "rawvideo",  "-pixel_format",
          "rgb24",     "-video_size",
          size,        "-framerate",
          rate,        "-i",
          "pipe:0",    "-an",
          "-vf",       "pad=ceil(iw/2)*2:ceil(ih/2)*2",
          "-c:v",      "libx264",
          "-pix_fmt",  "yuv420p",
          "-movflags", "+faststart",
          "-f",        "mp4",
          "-y",        out};
}

}  // namespace

std::string FfmpegProgram() {
  const char* env = std::getenv("WRENCHGRASP_FFMPEG");
  return env && *env ? env : "ffmpeg";
}

struct VideoWriter::Impl {
  Impl(const std::string& path, std::string program) : file(path, "--video"), ffmpeg(program) {}
  ~Impl() {
    if (input >= 0) ::close(input);
    if (errors) std::fclose(errors);
  }
  // ffmpeg's stderr so far, its last kQuotedStderr characters.
  std::string Stderr() const;
  // Waits for ffmpeg (killing it after `patience` seconds when > 0); "" when it exited with status
  // 0, else how it ended and its stderr.
  std::string Reap(double patience = 0);
  [[noreturn]] void Fail(const std::string& what);

  core::AtomicFile file;
  std::string ffmpeg;
  int width = 0, height = 0;
  int input = -1;               // our end of ffmpeg's stdin (a socket: send() without SIGPIPE)
  std::FILE* errors = nullptr;  // ffmpeg's stderr
  pid_t pid = -1;
  std::vector<std::uint8_t> rgb;  // a grey frame expanded to RGB
};

std::string VideoWriter::Impl::Stderr() const {
  std::string text;
  if (!errors) return text;
  std::fflush(errors);
  std::rewind(errors);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), errors)) > 0;)
    text.append(buffer, n);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  if (text.size() > kQuotedStderr) text = "..." + text.substr(text.size() - kQuotedStderr);
  return text;
}

std::string VideoWriter::Impl::Reap(double patience) {
  int status = 0;
  pid_t reaped = 0;
  for (double waited = 0; patience > 0 && reaped == 0 && waited < patience; waited += 0.01) {
    reaped = ::waitpid(pid, &status, WNOHANG);
    if (reaped == 0) ::usleep(10000);
  }
  if (reaped == 0 && patience > 0) ::kill(pid, SIGKILL);  // it would not end by itself
  while (reaped <= 0) {
    reaped = ::waitpid(pid, &status, 0);
    if (reaped < 0 && errno != EINTR) {
      pid = -1;
      return Errno("waiting for " + ffmpeg);
    }
  }
  pid = -1;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  const std::string how = WIFEXITED(status)
                              ? "exited with status " + std::to_string(WEXITSTATUS(status))
                              : "was killed by signal " + std::to_string(WTERMSIG(status));
  const std::string text = Stderr();
  return ffmpeg + " " + how + (text.empty() ? " and printed nothing" : ": " + text);
}

void VideoWriter::Impl::Fail(const std::string& what) {
  throw std::runtime_error("cannot write the video " + file.path() + ": " + what);
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps,
                         const std::string& ffmpeg)
    : impl_(std::make_unique<Impl>(path, ffmpeg)) {
  impl_->width = width;
  impl_->height = height;
  const std::vector<std::string> args =
      FfmpegArguments(ffmpeg, width, height, fps, impl_->file.temp_path());
  int sockets[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) < 0)
    impl_->Fail(Errno("socketpair"));
  impl_->input = sockets[0];
  impl_->errors = std::tmpfile();
  if (!impl_->errors) {
    ::close(sockets[1]);
    impl_->Fail(Errno("a file for ffmpeg's stderr"));
  }
  ::shutdown(sockets[0], SHUT_RD);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sockets[1], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fileno(impl_->errors), STDERR_FILENO);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int spawned =
      ::posix_spawnp(&impl_->pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(sockets[1]);
  if (spawned != 0) {
    impl_->pid = -1;
    impl_->Fail("cannot start '" + ffmpeg + "' (" + std::strerror(spawned) +
                "); install Debian's ffmpeg package (scripts/setup.sh) or set WRENCHGRASP_FFMPEG");
  }
}

VideoWriter::~VideoWriter() {
  if (impl_->pid > 0) {
    ::kill(impl_->pid, SIGKILL);
    impl_->Reap();
  }
  // impl_->file removes the temporary video unless Close() committed it
}

void VideoWriter::Write(const core::Image& frame) {
  if (frame.width != impl_->width || frame.height != impl_->height)
    throw std::runtime_error("video frame size differs from the stream's");
  if (impl_->pid < 0) impl_->Fail("the stream is closed");
  const std::uint8_t* bytes = frame.data.data();
  std::size_t size = frame.data.size();
  if (frame.channels == 1) {
    impl_->rgb.resize(3 * size);
    for (std::size_t i = 0; i < size; ++i)
      impl_->rgb[3 * i] = impl_->rgb[3 * i + 1] = impl_->rgb[3 * i + 2] = bytes[i];
    bytes = impl_->rgb.data();
    size = impl_->rgb.size();
  }
  while (size > 0) {
    const ssize_t sent = ::send(impl_->input, bytes, size, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent < 0) {
      const std::string why = Errno("sending a frame to " + impl_->ffmpeg);
      // it stopped reading, so it is ending; an ffmpeg that does not end is killed
      const std::string ended = impl_->Reap(kPatienceAfterFailure);
      impl_->Fail(ended.empty() ? why : ended);
    }
    bytes += sent;
    size -= std::size_t(sent);
  }
  ++frames_;
}

void VideoWriter::Close() {
  if (impl_->file.committed()) return;
  if (impl_->pid < 0) impl_->Fail("the stream is closed");
  ::close(impl_->input);  // end of stream: ffmpeg finishes the file and exits
  impl_->input = -1;
  const std::string failure = impl_->Reap();
  if (!failure.empty()) impl_->Fail(failure);
  impl_->file.Commit();
}

}  // namespace wg::render
