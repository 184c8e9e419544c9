// The NLopt refiners' stall rule (refine/nlopt/stall_watch.hpp): the watch itself, and the rule in
// real SLSQP and L-BFGS runs on MSPGPP seeds of the paper scenario: a short patience ends runs as
// "stalled" with fewer calls than without it, deterministically, and never makes a path worse.
#include <doctest/doctest.h>

#include <map>
#include <string>

#include "nlopt/stall_watch.hpp"
#include "seed_fixtures.hpp"
#include "sprout/refine/builtin_refiners.hpp"

using namespace sprout;
using nlopt_detail::StallRule;
using nlopt_detail::StallWatch;
using test::paper_seeds;
using test::Seeds;

namespace {

RefineResult refine(const std::string& name, const Seeds& seeds,
                    const std::map<std::string, std::string>& settings) {
  const RefinerRegistry registry = builtin_refiner_registry();
  OptionValues options = registry.default_options(name);
  for (const auto& [option, value] : settings) options.set(option, value);
  return registry.create(name, options)->refine(seeds.problem, seeds.candidates, {});
}

}  // namespace

TEST_CASE("stall watch: no stall before the first feasible value") {
  const StallWatch watch(StallRule{5, 1e-3});
  CHECK_FALSE(watch.stalled(0));
  CHECK_FALSE(watch.stalled(1000));
}

TEST_CASE("stall watch: stalls `iterations` calls after the last improvement that counts") {
  StallWatch watch(StallRule{5, 1e-3});
  watch.feasible(100, 10);
  CHECK_FALSE(watch.stalled(14));
  CHECK(watch.stalled(15));
  // 0.05 % lower: below the tolerance, so the count goes on from call 10.
  watch.feasible(99.95, 12);
  CHECK(watch.stalled(15));
  // 1 % lower: counts, the patience starts again.
  watch.feasible(99, 13);
  CHECK_FALSE(watch.stalled(17));
  CHECK(watch.stalled(18));
}

TEST_CASE("stall watch: the tolerance is relative to the value's magnitude") {
  StallWatch watch(StallRule{3, 0.1});
  watch.feasible(-100, 0);
  watch.feasible(-105, 1);  // 5 % of 100: not enough
  CHECK(watch.stalled(3));
  watch.feasible(-115, 2);  // 15 %: counts
  CHECK_FALSE(watch.stalled(4));
}

TEST_CASE("stall watch: iterations 0 never stalls") {
  StallWatch watch(StallRule{0, 1e-3});
  watch.feasible(1, 0);
  CHECK_FALSE(watch.stalled(1'000'000));
}

TEST_CASE("nlopt stall rule: a short patience stops SLSQP and L-BFGS early, never worse") {
  const Seeds& seeds = paper_seeds();
  for (const std::string name : {"nlopt:LD_SLSQP", "nlopt:LD_LBFGS"}) {
    CAPTURE(name);
    const RefineResult off = refine(name, seeds, {{"stall_iterations", "0"}});
    const std::map<std::string, std::string> short_patience = {{"stall_iterations", "3"},
                                                               {"stall_tol_rel", "0.01"}};
    const RefineResult on = refine(name, seeds, short_patience);
    const RefineResult again = refine(name, seeds, short_patience);
    REQUIRE(on.reports.size() == off.reports.size());
    std::size_t stalled = 0;
    for (std::size_t i = 0; i < on.reports.size(); ++i) {
      const RefineReport& r = on.reports[i];
      CAPTURE(r.message);
      CHECK(off.reports[i].status != "stalled");
      CHECK(r.after <= r.before);
      CHECK(r.evaluations <= off.reports[i].evaluations);
      CHECK(r.after == again.reports[i].after);
      CHECK(r.evaluations == again.reports[i].evaluations);
      if (r.status != "stalled") continue;
      ++stalled;
      CHECK(r.evaluations < off.reports[i].evaluations);
      CHECK(r.message.find("improved by less than") != std::string::npos);
    }
    CHECK(stalled > 0);
  }
}
