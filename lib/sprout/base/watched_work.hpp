#pragma once
// Work that runs on a thread of its own while the thread that started it keeps watching: it waits
// in short periods and, between them, does what only it may do (draw a progress line, run
// Python's signal handlers, call a user's callback). The front ends that show progress and honour
// a stop request (the command line's RunWatch, Python's plan) all watch a plan this way.
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace sprout {

class WatchedWork {
 public:
  explicit WatchedWork(std::function<void()> work);  // starts it
  ~WatchedWork();                                    // waits for it to end
  WatchedWork(const WatchedWork&) = delete;
  WatchedWork& operator=(const WatchedWork&) = delete;

  // Waits at most `period` for the work to end, and returns at once when it does (so that
  // watching costs a short run nothing); true when it has ended.
  bool wait_for(std::chrono::milliseconds period);
  // Once the work has ended (or waiting until it does): rethrows what it threw.
  void finish();

 private:
  std::mutex mutex_;
  std::condition_variable ended_;
  bool done_ = false;
  std::exception_ptr error_;
  std::thread worker_;  // last: started once the members it signals exist
};

}  // namespace sprout
