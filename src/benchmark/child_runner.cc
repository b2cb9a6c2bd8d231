#include "benchmark/child_runner.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>

extern char** environ;

namespace wg::benchmark {
namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  int index;
  Clock::time_point start;
};

pid_t Spawn(const ChildJob& job) {
  std::filesystem::create_directories(std::filesystem::path(job.log_path).parent_path());
  const std::string part = job.log_path + ".part";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, part.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) throw std::runtime_error("cannot start " + job.argv[0] + ": " + std::strerror(err));
  return pid;
}

ChildResult Finish(const ChildJob& job, int status, Clock::time_point start) {
  ChildResult r;
  r.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (WIFEXITED(status)) {
    r.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
  }
  std::error_code ec;
  std::filesystem::rename(job.log_path + ".part", job.log_path, ec);
  return r;
}

}  // namespace

void RunChildren(const std::vector<ChildJob>& jobs, int parallel, const ChildDoneFn& done) {
  std::map<pid_t, Running> running;
  size_t next = 0;
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && int(running.size()) < std::max(1, parallel)) {
      running[Spawn(jobs[next])] = {int(next), Clock::now()};
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const Running r = it->second;
    running.erase(it);
    done(r.index, Finish(jobs[r.index], status, r.start));
  }
}

bool StoppedFromOutside(const ChildResult& r) {
  return r.signal == SIGTERM || r.signal == SIGINT || r.signal == SIGHUP || r.signal == SIGKILL;
}

}  // namespace wg::benchmark
