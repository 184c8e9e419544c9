// WatchedWork, the loop of every front end that watches a plan: the watcher's waits end when the
// work does, never before, and what the work throws reaches the watcher.
#include <doctest/doctest.h>

#include <chrono>
#include <future>
#include <stdexcept>

#include "sprout/base/watched_work.hpp"

using namespace std::chrono_literals;

TEST_CASE("watched work: a wait ends without the work while it runs, and with it once it ends") {
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  bool ran = false;
  sprout::WatchedWork work([&] {
    released.wait();  // held until the test lets it go: no reliance on timing
    ran = true;
  });
  CHECK_FALSE(work.wait_for(1ms));
  CHECK_FALSE(work.wait_for(1ms));
  release.set_value();
  while (!work.wait_for(100ms)) {
  }
  CHECK(ran);
  CHECK(work.wait_for(0ms));  // and stays ended
  CHECK_NOTHROW(work.finish());
}

TEST_CASE("watched work: what the work throws is rethrown by finish, once") {
  sprout::WatchedWork work([] { throw std::runtime_error("seeder fault"); });
  CHECK_THROWS_WITH_AS(work.finish(), "seeder fault", std::runtime_error);
  CHECK_NOTHROW(work.finish());
}

TEST_CASE("watched work: an unwatched work is waited for by the destructor") {
  int value = 0;
  {
    sprout::WatchedWork work([&] { value = 42; });
  }
  CHECK(value == 42);
}
