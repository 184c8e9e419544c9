#pragma once
// `sprout ARGS` started in the background by a test, to be signalled or killed while it works.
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

namespace sprout::test {

// `sprout ARGS` started in the background, stdout and stderr in files of `dir`.
class BackgroundSprout {
 public:
  BackgroundSprout(const TempDir& dir, const std::vector<std::string>& args)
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
      if (contains(stderr_text(), text)) return true;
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
  std::string stdout_text() const { return read_text(out_); }
  std::string stderr_text() const { return read_text(err_); }

 private:
  std::filesystem::path out_, err_;
  pid_t pid_ = -1;
};

}  // namespace sprout::test
