#include "run_watch.hpp"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "sprout/base/watched_work.hpp"

namespace sprout::cli {
namespace {

using Clock = std::chrono::steady_clock;

// What the handler may touch: a lock-free pointer and a sig_atomic_t, nothing else.
std::atomic<RunControl*> watched_control{nullptr};
volatile std::sig_atomic_t stop_signal = 0;
struct sigaction previous_int, previous_term;

extern "C" void on_stop_signal(int signal) {
  stop_signal = signal;
  if (RunControl* control = watched_control.load()) control->request_stop();
}

void install(int signal, struct sigaction& previous) {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  // The first signal asks the run to stop; the handler is then reset, so that a second one
  // ends the process as the signal would.
  action.sa_flags = SA_RESETHAND;
  sigaction(signal, &action, &previous);
}

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, s < 10 ? "%.1f s" : "%.0f s", s);
  return text;
}

std::string stage_text(const Progress& p) {
  const std::string of = std::to_string(p.step) + "/" + std::to_string(p.steps);
  if (p.stage == "seed") return "seeding, iteration " + of;
  if (p.stage == "shortcut") return "shortcut of " + std::to_string(p.steps) + " candidate(s)";
  if (p.stage == "refine") return "refinement, " + of + " candidate(s) done";
  if (p.stage == "pareto") return "generation " + of;
  return p.stage + " " + of;
}

}  // namespace

RunWatch::RunWatch(const CommonOptions& options)
    : started_(Clock::now()), stage_started_(started_), last_drawn_(started_) {
  on_terminal_ = isatty(STDERR_FILENO) == 1;
  enabled_ = !options.quiet && (options.progress || on_terminal_);
  stop_signal = 0;
  watched_control.store(&control_);
  install(SIGINT, previous_int);
  install(SIGTERM, previous_term);
}

RunWatch::~RunWatch() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
  watched_control.store(nullptr);
}

int RunWatch::signal() const {
  return stop_signal;
}

int RunWatch::exit_code(int otherwise) const {
  return stop_signal != 0 ? 128 + stop_signal : otherwise;
}

void RunWatch::run(const std::function<void()>& work) {
  WatchedWork running(work);
  while (!running.wait_for(std::chrono::milliseconds(100))) {
    if (enabled_) draw(false);
  }
  if (enabled_) draw(true);  // the work has ended: its last news
  running.finish();          // rethrows what it threw
}

void RunWatch::draw(bool final_line) {
  std::size_t reports = 0;
  const Progress p = control_.latest(&reports);
  const auto now = Clock::now();
  if (p.stage != stage_) {
    stage_ = p.stage;
    stage_started_ = now;
  }
  if (on_terminal_) {
    if (final_line) {
      if (line_open_) std::cerr << "\r\033[K" << std::flush;  // the summary line follows
      line_open_ = false;
      return;
    }
    if (seconds_between(started_, now) < 1.0 || reports == 0) return;
  } else {
    // Plain lines: one every half second while news comes in, and the last state at the end.
    if (reports == reports_drawn_) return;
    if (!final_line && seconds_between(last_drawn_, now) < 0.5) return;
  }
  const double elapsed = seconds_between(started_, now);
  std::string text = "sprout: ";
  if (p.tasks > 0) {
    text += "run " + std::to_string(p.task_index + 1) + "/" + std::to_string(p.tasks) + " (" +
            p.task + ")" + (p.stage.empty() ? "" : ", ");
  }
  if (!p.stage.empty()) text += stage_text(p);
  char best[48];
  std::snprintf(best, sizeof best, ", best Z %.2f", p.best);
  text += std::isfinite(p.best) ? best : ", no feasible path yet";
  text += ", " + seconds_text(elapsed);
  // The estimate: by runs done for a bench, by the stage's own steps for a plan.
  double left = -1;
  if (p.tasks > 0 && p.task_index > 0) {
    left =
        elapsed / static_cast<double>(p.task_index) * static_cast<double>(p.tasks - p.task_index);
  } else if (p.tasks == 0 && p.step > 0 && p.step < p.steps) {
    left = seconds_between(stage_started_, now) / static_cast<double>(p.step) *
           static_cast<double>(p.steps - p.step);
  }
  if (left >= 0) text += ", about " + seconds_text(left) + " left" + (p.tasks > 0 ? "" : " in it");
  if (control_.stop_requested()) text += ", stopping";
  if (on_terminal_) {
    std::cerr << "\r\033[K" << text << std::flush;
    line_open_ = true;
  } else {
    std::cerr << text << "\n" << std::flush;
  }
  reports_drawn_ = reports;
  last_drawn_ = now;
}

}  // namespace sprout::cli
