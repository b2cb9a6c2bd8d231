// Progress of grasp generation on stderr: a bar with rate and time left on a terminal, plain
// log lines every 5 s otherwise (logs, CI).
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

}  // namespace wg::app
