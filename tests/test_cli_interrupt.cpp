// The command line's progress line and its interruption (docs/cli.md, "Progress and
// interruption"): SIGINT or SIGTERM stops `plan` and `bench`, which write the best result so
// far, marked interrupted, atomically, and exit 128 + the signal; --progress draws progress on a
// stderr that is not a terminal, and --quiet silences it.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "background_sprout.hpp"
#include "cli_runner.hpp"

using namespace sprout;

TEST_CASE("cli interrupt: SIGINT and SIGTERM stop a plan, which writes its best path so far") {
  for (const int signal : {SIGINT, SIGTERM}) {
    CAPTURE(signal);
    const test::TempDir dir;
    const std::string result = dir.file("result.json").string();
    const std::string figure = dir.file("plan.svg").string();
    test::BackgroundSprout run(dir, {"plan", "paper", "--iterations", "10000000", "--progress",
                                     "--out", result, "--svg", figure});
    // The progress line says the seeding is under way (iterations go by every few ms).
    REQUIRE(run.wait_for_stderr("seeding, iteration", 60));
    run.send(signal);
    const int code = run.wait();
    const std::string err = run.stderr_text();
    CAPTURE(err);
    CHECK(code == 128 + signal);
    CHECK(test::contains(err, "interrupted: the best path so far is the result"));
    const auto report = test::parse_json(test::read_text(result));
    CHECK(report.at("interrupted") == true);
    CHECK(report.at("stop_reason") == "interrupted");
    CHECK(report.at("status") == "feasible");
    CHECK(report.at("path").size() == 100);
    CHECK(report.at("iterations").get<std::size_t>() < 10000000);
    CHECK(test::contains(test::read_text(figure), "</svg>"));
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
      CAPTURE(entry.path().string());
      CHECK_FALSE(test::contains(entry.path().filename().string(), ".tmp"));  // no partial file
    }
    CHECK(run.stdout_text().empty());
  }
}

TEST_CASE("cli interrupt: a stopped bench writes the runs made, marked interrupted") {
  const test::TempDir dir;
  const std::string out = dir.file("bench").string();
  test::BackgroundSprout run(dir, {"bench", "paper", "--seeders", "pso", "--runs", "10000",
                                   "--iterations", "5", "--progress", "--out", out});
  // Run 2 under way: run 1 is made (on a slow build one PSO run outlasts the first line).
  REQUIRE(run.wait_for_run(2, 120));
  run.send(SIGINT);
  CHECK(run.wait() == 130);
  const auto report = test::parse_json(test::read_text(dir.file("bench/bench.json")));
  CHECK(report.at("interrupted") == true);
  const std::size_t runs = report.at("runs").size();
  CHECK(runs >= 1);
  CHECK(runs < 10000);
  CHECK(report.at("summaries").at(0).at("runs") == runs);
  CHECK(test::contains(test::read_text(dir.file("bench/summary.md")), "Interrupted"));
}

TEST_CASE("cli progress: --progress draws lines on a stderr that is no terminal; --quiet none") {
  const test::TempDir dir;
  const std::string result = dir.file("r.json").string();
  SUBCASE("--progress: the stages of a plan, then the summary") {
    const test::Run r =
        test::run_sprout(dir, "plan paper --progress --out " + test::quoted(result));
    test::check_clean(r);
    CHECK(r.code == 0);
    CAPTURE(r.err);
    // At least the last state is drawn, whatever the machine's speed: the refinement, done.
    CHECK(test::contains(r.err, "sprout: refinement, 5/5 candidate(s) done, best Z "));
    CHECK(test::contains(r.err, "mspgpp + nlopt:LD_SLSQP on 'paper'"));
  }
  SUBCASE("--quiet wins over --progress") {
    const test::Run r =
        test::run_sprout(dir, "plan paper --quiet --progress --out " + test::quoted(result));
    test::check_clean(r);
    CHECK(r.code == 0);
    CHECK(r.err.empty());
  }
  SUBCASE("without --progress, a stderr that is no terminal gets the summary alone") {
    const test::Run r = test::run_sprout(dir, "plan paper --out " + test::quoted(result));
    CHECK(r.code == 0);
    CHECK_FALSE(test::contains(r.err, "sprout: seeding"));
    CHECK(test::lines_of(r.err).size() == 1);
  }
}
