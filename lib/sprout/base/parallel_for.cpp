#include "sprout/base/parallel_for.hpp"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace sprout {
namespace {

// Set while a thread runs a parallel_for task: a parallel_for inside one stays on its thread.
thread_local bool in_parallel_task = false;

}  // namespace

std::size_t available_cores() {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof allowed, &allowed) == 0) {
    const int count = CPU_COUNT(&allowed);
    if (count > 0) return static_cast<std::size_t>(count);
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

std::size_t worker_count(std::size_t threads, std::size_t n) {
  if (threads == 0) threads = available_cores();
  return std::max<std::size_t>(1, std::min(threads, n));
}

void parallel_for(std::size_t n, std::size_t threads,
                  const std::function<void(std::size_t)>& task) {
  // One slot per index: nothing may leave a worker thread (that would be std::terminate).
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  const auto work = [&] {
    const bool outer = in_parallel_task;
    in_parallel_task = true;
    for (std::size_t i = 0; !stop.load() && (i = next.fetch_add(1)) < n;) {
      try {
        task(i);
      } catch (...) {
        errors[i] = std::current_exception();
        stop.store(true);
      }
    }
    in_parallel_task = outer;
  };
  std::vector<std::thread> helpers;
  const std::size_t count = in_parallel_task ? 1 : worker_count(threads, n);
  helpers.reserve(count - 1);
  for (std::size_t k = 1; k < count; ++k) {
    try {
      helpers.emplace_back(work);
    } catch (const std::system_error&) {
      break;
    }
  }
  work();
  for (auto& t : helpers) t.join();
  // Every index below the first failure of a sequential loop has run here too.
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace sprout
