// `sprout batch run` stopped from outside (docs/batch.md, "Signals and lost nodes"): killed by
// SIGKILL mid-task it leaves no partial result, and the rerun completes the rest; stopped by
// SIGTERM it writes nothing for the tasks under way and exits 128 + 15.
#include <doctest/doctest.h>
#include <signal.h>

#include "background_sprout.hpp"
#include "batch_fixtures.hpp"

using namespace sprout::test;
namespace fs = std::filesystem;

namespace {

// Tasks of a fraction of a second each (mspgpp at 600 iterations on paper).
std::string slow_manifest(int tasks) {
  std::string text;
  for (int i = 0; i < tasks; ++i) text += task_line("t" + std::to_string(i), "mspgpp", i + 1, 600);
  return text;
}

// Waits until DIR/tasks holds `n` results, at most `seconds`.
bool wait_for_results(const fs::path& tasks, std::size_t n, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    std::size_t found = 0;
    std::error_code ec;
    for (fs::directory_iterator it(tasks, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().extension() == ".json") ++found;
    }
    if (found >= n) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// Every visible result parses and is complete; returns how many there are.
std::size_t check_results_whole(const fs::path& tasks) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(tasks)) {
    const std::string name = e.path().filename().string();
    CAPTURE(name);
    if (name[0] == '.') continue;  // a temporary: never a result's name
    CHECK(e.path().extension() == ".json");
    const json r = parse_json(read_text(e.path()));
    CHECK(r.at("task").at("status") == "done");
    CHECK(r.contains("cost"));
    ++n;
  }
  return n;
}

}  // namespace

TEST_CASE(
    "batch signals: SIGKILL mid-task leaves no partial result, and the rerun completes the rest") {
  const TempDir dir;
  const int tasks = 6;
  const auto manifest = dir.write("tasks.jsonl", slow_manifest(tasks));
  const fs::path out = dir.file("out");
  {
    BackgroundSprout run(dir, {"batch", "run", manifest.string(), "--out", out.string()});
    // One task done, the next under way.
    REQUIRE(wait_for_results(out / "tasks", 1, 120));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    run.send(SIGKILL);
    CHECK(run.wait() == -1);
  }
  const std::size_t made = check_results_whole(out / "tasks");
  CHECK(made >= 1);
  CHECK(made < static_cast<std::size_t>(tasks));
  const Run status = run_sprout(dir, "batch status " + quoted(out.string()));
  CHECK(status.code == 1);
  const Run rerun =
      run_sprout(dir, "batch run " + quoted(manifest.string()) + " --out " + quoted(out.string()));
  check_clean(rerun);
  CHECK(rerun.code == 0);
  CHECK(contains(rerun.err, std::to_string(made) + " already there"));
  CHECK(check_results_whole(out / "tasks") == static_cast<std::size_t>(tasks));
  // The killed process's temporaries are gone too: the rerun removed them.
  for (const auto& e : fs::directory_iterator(out / "tasks")) {
    CAPTURE(e.path().string());
    CHECK_FALSE(contains(e.path().filename().string(), ".tmp-"));
  }
  CHECK(run_sprout(dir, "batch status " + quoted(out.string())).code == 0);
}

TEST_CASE("batch signals: SIGTERM stops the running tasks, which leave no result, exit 143") {
  const TempDir dir;
  const auto manifest = dir.write("tasks.jsonl", slow_manifest(6));
  const fs::path out = dir.file("out");
  BackgroundSprout run(
      dir, {"batch", "run", manifest.string(), "--out", out.string(), "--jobs", "2", "--progress"});
  REQUIRE(wait_for_results(out / "tasks", 1, 120));
  run.send(SIGTERM);
  CHECK(run.wait() == 128 + SIGTERM);
  CAPTURE(run.stderr_text());
  CHECK(contains(run.stderr_text(), "interrupted"));
  const std::size_t made = check_results_whole(out / "tasks");
  CHECK(made >= 1);
  CHECK(made < 6);
  for (const auto& e : fs::directory_iterator(out / "tasks")) {
    CHECK_FALSE(contains(e.path().filename().string(), ".tmp-"));  // it cleaned up itself
  }
}
