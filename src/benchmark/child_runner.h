// Runs commands as child processes, N at a time (posix_spawn), each with its standard output and
// error in a log file, so that one crashing run cannot take the others down. The log is written
// to <log>.part and renamed onto <log> when the child has ended.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace wg::benchmark {

struct ChildJob {
  std::vector<std::string> argv;  // argv[0] is the program's path
  std::string log_path;
};

struct ChildResult {
  int exit_code = -1;  // the child's exit status; -1 when it was killed by a signal
  int signal = 0;      // the signal that ended it, 0 when it exited
  double wall_seconds = 0;
};

// Whether a child was stopped from outside (SIGTERM, SIGINT, SIGHUP, SIGKILL: the scheduler, the
// user, the OOM killer) rather than ending by itself: its run never finished, so it leaves no
// report and a resumed or resubmitted shard runs it again. A crash (SIGSEGV, SIGABRT, ...) is an
// outcome of the run and is recorded.
bool StoppedFromOutside(const ChildResult& r);

// Called in the calling thread as each child ends: its index in `jobs` and its result.
using ChildDoneFn = std::function<void(int index, const ChildResult& result)>;

// Runs every job, at most `parallel` at a time, and returns when all have ended. Throws
// std::runtime_error when a child cannot be started or a log cannot be made.
void RunChildren(const std::vector<ChildJob>& jobs, int parallel, const ChildDoneFn& done);

}  // namespace wg::benchmark
