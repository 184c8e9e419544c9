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

#include "cli_runner.hpp"

using namespace sprout;

namespace {

// `sprout ARGS` started in the background, stdout and stderr in files of `dir`.
class BackgroundSprout {
 public:
  BackgroundSprout(const test::TempDir& dir, const std::vector<std::string>& args)
      : out_(dir.file("bg-stdout.txt")), err_(dir.file("bg-stderr.txt")) {
    pid_ = fork();
    REQUIRE(pid_ >= 0);
    if (pid_ == 0) {
      const int out = open(out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = open(err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(out, STDOUT_FILENO);
      dup2(err, STDERR_FILENO);
      std::vector<char*> argv{const_cast<char*>(SPROUT_CLI_PATH)};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(SPROUT_CLI_PATH, argv.data());
      _exit(127);
    }
  }
  // Waits until stderr holds `text` (the command is under way), at most `seconds`.
  bool wait_for_stderr(const std::string& text, double seconds) const {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      if (test::contains(stderr_text(), text)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  // Waits until the progress line names run `n` or a later one (runs before it are made), at
  // most `seconds`.
  bool wait_for_run(std::size_t n, double seconds) const {
    const std::regex run_number("run ([0-9]+)/");
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      const std::string text = stderr_text();
      for (std::sregex_iterator it(text.begin(), text.end(), run_number), end; it != end; ++it) {
        if (std::stoul((*it)[1]) >= n) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  void send(int signal) const { kill(pid_, signal); }
  // The exit code, or -1 when a signal ended it.
  int wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string stdout_text() const { return test::read_text(out_); }
  std::string stderr_text() const { return test::read_text(err_); }

 private:
  std::filesystem::path out_, err_;
  pid_t pid_ = -1;
};

}  // namespace

TEST_CASE("cli interrupt: SIGINT and SIGTERM stop a plan, which writes its best path so far") {
  for (const int signal : {SIGINT, SIGTERM}) {
    CAPTURE(signal);
    const test::TempDir dir;
    const std::string result = dir.file("result.json").string();
    const std::string figure = dir.file("plan.svg").string();
    BackgroundSprout run(dir, {"plan", "paper", "--iterations", "10000000", "--progress",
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
  BackgroundSprout run(dir, {"bench", "paper", "--seeders", "pso", "--runs", "10000",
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
    const test::Run r = test::run_sprout(dir, "plan paper --progress --out " + test::quoted(result));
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
