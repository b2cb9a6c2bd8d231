#include "app/progress.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>

namespace wg::app {

ProgressPrinter::ProgressPrinter(std::string label)
    : label_(std::move(label)), tty_(isatty(STDERR_FILENO) != 0) {}

void ProgressPrinter::operator()(const sim::GenerateProgress& p) {
  const int run_done = p.done - p.resumed;
  const double rate = p.elapsed > 0 ? run_done / p.elapsed : 0;
  // from the closings left, which take the time, when some have been timed
  const double eta = p.closings > 0 ? (p.closings_to_do - p.closings) * p.elapsed / p.closings
                     : rate > 0     ? (p.total - p.done) / rate
                                    : 0;
  const double frac = p.total > 0 ? double(p.done) / p.total : 1;
  if (tty_) {
    const int width = 30, fill = static_cast<int>(frac * width);
    std::string bar(fill, '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r%s [%s] %d/%d %5.1f%%  %.1f cand/s  ETA %.0f s  %d grasps ",
                 label_.c_str(), bar.c_str(), p.done, p.total, 100 * frac, rate, eta, p.grasps);
    if (p.done == p.total) std::fputs("\n", stderr);
    std::fflush(stderr);
  } else if (p.elapsed - last_ >= 5.0 || p.done == p.total) {
    last_ = p.elapsed;
    spdlog::info("{}: {}/{} candidates ({:.1f}%), {:.1f} cand/s, ETA {:.0f} s, {} grasps", label_,
                 p.done, p.total, 100 * frac, rate, eta, p.grasps);
  }
}

TaskProgressPrinter::TaskProgressPrinter(std::string label)
    : label_(std::move(label)), tty_(isatty(STDERR_FILENO) != 0) {}

void TaskProgressPrinter::operator()(int done, int total, double elapsed, const std::string& last) {
  const double per_task = done > 0 ? elapsed / done : 0;
  const double eta = per_task * (total - done);
  const double frac = total > 0 ? double(done) / total : 1;
  if (tty_) {
    const int width = 30, fill = static_cast<int>(frac * width);
    std::string bar(fill, '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r%s [%s] %d/%d %5.1f%%  %.1f s/run  ETA %.0f s  last %s   ",
                 label_.c_str(), bar.c_str(), done, total, 100 * frac, per_task, eta, last.c_str());
    if (done == total) std::fputs("\n", stderr);
    std::fflush(stderr);
  } else if (elapsed - last_ >= 5.0 || done == total) {
    last_ = elapsed;
    spdlog::info("{}: {}/{} runs ({:.1f}%), {:.1f} s/run, ETA {:.0f} s, last {}", label_, done,
                 total, 100 * frac, per_task, eta, last);
  }
}

}  // namespace wg::app
