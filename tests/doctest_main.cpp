#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <iostream>
#include <mutex>
#include <set>
#include <string>

namespace {

// A test that cannot run prints "SKIPPED: why" and returns (test_support.hpp); CTest counts it as
// skipped (SKIP_REGULAR_EXPRESSION, tests/CMakeLists.txt). doctest 2.4 has no run-time skip and
// would count it as passed, so when the binary runs outside CTest this listener names such tests
// at the end of the run.
class SkippedTestsListener final : public doctest::IReporter {
 public:
  explicit SkippedTestsListener(const doctest::ContextOptions&) {}
  void report_query(const doctest::QueryData&) override {}
  void test_run_start() override {}
  void test_run_end(const doctest::TestRunStats&) override {
    if (skipped_.empty()) return;
    std::cout << "[doctest] " << skipped_.size()
              << " test case(s) reported SKIPPED (doctest counts them as passed):";
    for (const auto& name : skipped_) std::cout << "\n  " << name;
    std::cout << std::endl;
  }
  void test_case_start(const doctest::TestCaseData& data) override { current_ = data.m_name; }
  void test_case_reenter(const doctest::TestCaseData&) override {}
  void test_case_end(const doctest::CurrentTestCaseStats&) override {}
  void test_case_exception(const doctest::TestCaseException&) override {}
  void subcase_start(const doctest::SubcaseSignature&) override {}
  void subcase_end() override {}
  void log_assert(const doctest::AssertData&) override {}
  void log_message(const doctest::MessageData& message) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (std::string(message.m_string.c_str()).rfind("SKIPPED:", 0) == 0) skipped_.insert(current_);
  }
  void test_case_skipped(const doctest::TestCaseData&) override {}

 private:
  std::mutex mutex_;
  std::string current_;
  std::set<std::string> skipped_;
};

}  // namespace

DOCTEST_REGISTER_LISTENER("sprout_skipped_tests", 1, SkippedTestsListener);
