#include "sprout/base/watched_work.hpp"

#include <utility>

namespace sprout {

WatchedWork::WatchedWork(std::function<void()> work)
    : worker_([this, work = std::move(work)] {
        std::exception_ptr error;
        try {
          work();
        } catch (...) {
          error = std::current_exception();
        }
        const std::lock_guard<std::mutex> lock(mutex_);
        error_ = error;
        done_ = true;
        ended_.notify_all();
      }) {}

WatchedWork::~WatchedWork() {
  if (worker_.joinable()) worker_.join();
}

bool WatchedWork::wait_for(std::chrono::milliseconds period) {
  std::unique_lock<std::mutex> lock(mutex_);
  return ended_.wait_for(lock, period, [this] { return done_; });
}

void WatchedWork::finish() {
  if (worker_.joinable()) worker_.join();
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

}  // namespace sprout
