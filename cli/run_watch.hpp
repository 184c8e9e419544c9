#pragma once
// How a long command runs: its work on a thread of its own while the command's thread watches.
// SIGINT and SIGTERM ask the work to stop (RunControl): the stages end at their next check and
// the command writes the best result so far, marked interrupted, and exits 128 + the signal
// (130 for Ctrl-C). A second signal ends the process at once, as it would without sprout.
// Meanwhile a progress line is drawn on stderr: redrawn in place on a terminal once the work has
// run for a second, as plain lines with --progress when stderr is not a terminal, never with
// --quiet (docs/cli.md, "Progress and interruption").
#include <chrono>
#include <functional>

#include "common_options.hpp"
#include "sprout/base/run_control.hpp"

namespace sprout::cli {

class RunWatch {
 public:
  explicit RunWatch(const CommonOptions& options);  // installs the signal handlers
  ~RunWatch();                                      // restores them
  RunWatch(const RunWatch&) = delete;
  RunWatch& operator=(const RunWatch&) = delete;

  RunControl& control() { return control_; }
  // Runs `work` on its own thread until it returns, drawing progress; rethrows what it throws.
  void run(const std::function<void()>& work);
  // The signal that asked the run to stop, 0 when none did.
  int signal() const;
  // The exit code for an interrupted run (128 + signal), or `otherwise`.
  int exit_code(int otherwise) const;

 private:
  void draw(bool final_line);

  RunControl control_;
  bool enabled_ = false, on_terminal_ = false;
  std::chrono::steady_clock::time_point started_, stage_started_, last_drawn_;
  std::string stage_;  // the stage of the last report seen (its start times the estimate)
  std::size_t reports_drawn_ = 0;
  bool line_open_ = false;  // a terminal line drawn in place, to be cleared
};

}  // namespace sprout::cli
