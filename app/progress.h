// Progress on stderr: a bar with rate and time left on a terminal, plain log lines every 5 s
// otherwise (logs, CI). ProgressPrinter for grasp generation, TaskProgressPrinter for a count of
// tasks (the runs of bench agent).
#pragma once

#include <string>

#include "sim/grasp_generator.h"

namespace wg::app {

class ProgressPrinter {
 public:
  explicit ProgressPrinter(std::string label = "grasps");
  void operator()(const sim::GenerateProgress& p);

 private:
  std::string label_;
  bool tty_;
  double last_ = -1e9;
};

class TaskProgressPrinter {
 public:
  explicit TaskProgressPrinter(std::string label);
  // `done` of `total` tasks after `elapsed` seconds; `last` names the task that just ended.
  void operator()(int done, int total, double elapsed, const std::string& last);

 private:
  std::string label_;
  bool tty_;
  double last_ = -1e9;
};

}  // namespace wg::app
