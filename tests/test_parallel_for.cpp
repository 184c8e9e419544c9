// parallel_for: every index once, the caller's results by index, and errors as a loop's.
#include <doctest/doctest.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "sprout/base/parallel_for.hpp"

using namespace sprout;

TEST_CASE("parallel_for runs every index exactly once, on any number of threads") {
  for (std::size_t threads : {1, 2, 3, 8}) {
    CAPTURE(threads);
    std::vector<std::atomic<int>> runs(37);
    parallel_for(runs.size(), threads, [&](std::size_t i) { ++runs[i]; });
    for (const auto& r : runs) CHECK(r.load() == 1);
  }
}

TEST_CASE("parallel_for uses more than one thread when asked, and none for one task") {
  std::vector<std::thread::id> ids(2);
  std::atomic<int> arrived{0};
  parallel_for(2, 2, [&](std::size_t i) {
    ids[i] = std::this_thread::get_id();
    // Each task waits for the other, so that one thread cannot take both; on one thread the
    // wait would never end, hence the (generous) deadline.
    ++arrived;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (arrived.load() < 2 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::yield();
    }
  });
  CHECK(ids[0] != ids[1]);
  CHECK(worker_count(2, 1) == 1);
  CHECK(worker_count(5, 3) == 3);
  CHECK(worker_count(0, 1000) >= 1);
}

TEST_CASE("parallel_for rethrows the lowest failed index, as a sequential loop would") {
  for (std::size_t threads : {1, 2, 4}) {
    CAPTURE(threads);
    try {
      parallel_for(10, threads, [](std::size_t i) {
        if (i == 3 || i == 4) throw std::runtime_error("task " + std::to_string(i));
      });
      FAIL("no exception");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()) == "task 3");
    }
  }
}

TEST_CASE("parallel_for starts nothing new after a failure on one thread") {
  std::vector<int> ran(6, 0);
  CHECK_THROWS_AS(parallel_for(6, 1,
                               [&](std::size_t i) {
                                 ran[i] = 1;
                                 if (i == 2) throw std::logic_error("stop");
                               }),
                  std::logic_error);
  CHECK(ran == std::vector<int>{1, 1, 1, 0, 0, 0});
}

TEST_CASE("parallel_for: one per core means the cores this thread may run on") {
  cpu_set_t before;
  CPU_ZERO(&before);
  REQUIRE(sched_getaffinity(0, sizeof before, &before) == 0);
  CHECK(sprout::available_cores() == static_cast<std::size_t>(CPU_COUNT(&before)));
  int first = 0;
  while (!CPU_ISSET(first, &before)) ++first;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  REQUIRE(sched_setaffinity(0, sizeof one, &one) == 0);  // as `taskset -c` or a 1-CPU job would
  CHECK(sprout::available_cores() == 1);
  CHECK(sprout::worker_count(0, 8) == 1);
  REQUIRE(sched_setaffinity(0, sizeof before, &before) == 0);
  CHECK(sprout::available_cores() == static_cast<std::size_t>(CPU_COUNT(&before)));
}
