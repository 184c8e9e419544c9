// SLSQP's evaluation budget scaled by the candidate's size (refine/nlopt/size_scaled_budget.hpp):
// the rule itself, and real SLSQP runs on MSPGPP seeds of the paper scenario, where a reference
// below their 30 variables shrinks the budget and the reports say so.
#include <doctest/doctest.h>

#include <map>
#include <string>

#include "nlopt/size_scaled_budget.hpp"
#include "seed_fixtures.hpp"
#include "sprout/refine/builtin_refiners.hpp"

using namespace sprout;
using nlopt_detail::kFewestScaledCalls;
using nlopt_detail::size_scaled_calls;
using test::paper_seeds;
using test::Seeds;

namespace {

RefineResult slsqp(const Seeds& seeds, const std::string& budget_variables) {
  const RefinerRegistry registry = builtin_refiner_registry();
  OptionValues options = registry.default_options("nlopt:LD_SLSQP");
  options.set("budget_variables", budget_variables);
  return registry.create("nlopt:LD_SLSQP", options)->refine(seeds.problem, seeds.candidates, {});
}

}  // namespace

TEST_CASE("size-scaled budget: up to the reference, and without one, the cap is kept") {
  CHECK(size_scaled_calls(2000, 30, 120) == 2000);
  CHECK(size_scaled_calls(2000, 120, 120) == 2000);
  CHECK(size_scaled_calls(2000, 282, 0) == 2000);
  CHECK(size_scaled_calls(0, 282, 120) == 0);  // no limit stays no limit
}

TEST_CASE("size-scaled budget: above the reference it falls with the cube of the size") {
  const std::size_t at_twice = size_scaled_calls(2000, 240, 120);
  CHECK(at_twice == 2000 / 8);
  CHECK(size_scaled_calls(4000, 240, 120) == 2 * at_twice);  // proportional to the cap
  CHECK(size_scaled_calls(2000, 241, 120) < at_twice);
  // Never below the floor, and never above the cap even when the floor is.
  CHECK(size_scaled_calls(2000, 100000, 120) == kFewestScaledCalls);
  CHECK(size_scaled_calls(5, 100000, 120) == 5);
}

TEST_CASE("size-scaled budget: SLSQP keeps to the scaled budget, never worse than the seeds") {
  const Seeds& seeds = paper_seeds();
  REQUIRE_FALSE(seeds.candidates.empty());
  // 10 variables: a third of a 12-point candidate's 30, which leaves it 1/27 of the 2000 calls.
  const std::size_t reference = 10;
  const RefineResult whole = slsqp(seeds, "0");
  const RefineResult shrunk = slsqp(seeds, std::to_string(reference));
  REQUIRE(shrunk.reports.size() == seeds.candidates.size());
  REQUIRE(whole.reports.size() == seeds.candidates.size());
  bool cut = false;
  for (std::size_t i = 0; i < shrunk.reports.size(); ++i) {
    const RefineReport& r = shrunk.reports[i];
    CAPTURE(r.message);
    const std::size_t variables = 3 * (seeds.candidates[i].control_points.size() - 2);
    const std::size_t scaled = size_scaled_calls(2000, variables, reference);
    CHECK(scaled < 2000);
    CHECK(r.evaluations <= scaled);
    CHECK(r.after <= r.before);
    if (whole.reports[i].evaluations <= scaled) continue;
    cut = true;
    CHECK(r.status == "maxeval");
    CHECK(r.message.find("budget_variables " + std::to_string(reference)) != std::string::npos);
  }
  CHECK(cut);  // some whole run takes more calls than its scaled budget
}
