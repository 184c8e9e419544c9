// Acceptance is the pipeline's, not the refiner's: refiners of the user's own that propose a
// worse, an infeasible, a non-finite or a displaced path, or that throw, leave every seed
// standing, and the report says why. Each check would fail if the proposal were taken as it is.
#include <doctest/doctest.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <stdexcept>

#include "scenario_fixtures.hpp"
#include "sprout/io/path_io.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/pipeline/planner.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"

using namespace sprout;

namespace {

// A refiner of the user's own whose proposal for each seed is `offer`'s, status "success".
class OfferingRefiner final : public Refiner {
 public:
  using Offer = std::function<std::vector<ProposedPoint>(const Candidate& seed)>;
  explicit OfferingRefiner(Offer offer, std::string message = {})
      : offer_(std::move(offer)), message_(std::move(message)) {}
  RefineProposal propose(const Problem&, const Candidate& seed,
                         const RefineBudget&) const override {
    RefineProposal p;
    p.points = offer_(seed);
    p.status = "success";
    p.message = message_;
    p.iterations = p.evaluations = 1;
    return p;
  }

 private:
  Offer offer_;
  std::string message_;
};

class ThrowingProposer final : public Refiner {
 public:
  RefineProposal propose(const Problem&, const Candidate&, const RefineBudget&) const override {
    throw std::runtime_error("injected proposal fault");
  }
};

const Problem& problem() {
  static const Problem paper = test::paper_problem();
  return paper;
}

PlanRequest acceptance_request() {
  PlanRequest r;
  r.seeding = {4, {30, 0, 0}, 3};
  r.threads = 1;
  // Acceptance is judged against the seeds themselves, with no shortcut between (its own tests:
  // test_control_shortcut.cpp).
  r.shortcut_evaluations = 0;
  return r;
}

PlanResult plan_with(const Refiner* refiner) {
  const SeederRegistry seeders = builtin_seeder_registry();
  return plan_path(problem(), *seeders.create("mspgpp", seeders.default_options("mspgpp")), refiner,
                   acceptance_request());
}

// The exact evaluation of the spline that `controls` stand for.
Evaluation exact(const Waypoints& controls) {
  const Scenario& s = problem().scenario();
  return problem().objective->evaluate(
      BSplineBasis(controls.size(), problem().spline.degree, s.evaluation.samples)
          .evaluate(controls));
}

// The straight start-target line as `m` control points: a spline that ignores every threat.
Waypoints straight_controls(std::size_t m) {
  const Scenario& s = problem().scenario();
  Waypoints c(m);
  for (std::size_t i = 0; i < m; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(m - 1);
    c[i] = (1 - t) * s.start + t * s.target;
  }
  c.back() = s.target;
  return c;
}

// Every seed stands: no report accepted, each says `why` and that the seed is kept, and the
// plan's candidates are the seeds themselves, best exact Z first.
void check_seeds_kept(const PlanResult& r, const std::string& why) {
  REQUIRE(r.found());
  CHECK(r.refine_stage.status == "ok");
  REQUIRE(r.refinement.has_value());
  const auto& seeds = r.seeding.candidates;
  REQUIRE(seeds.size() >= 2);
  REQUIRE(r.refinement->reports.size() == seeds.size());
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    CAPTURE(i);
    const RefineReport& rep = r.refinement->reports[i];
    CAPTURE(rep.message);
    CHECK_FALSE(rep.accepted);
    CHECK(rep.before == seeds[i].evaluation.total);
    CHECK(rep.after == seeds[i].evaluation.total);
    CHECK(rep.route_after == seeds[i].route);
    CHECK(doctest::String(rep.message.c_str()) == doctest::Contains(why.c_str()));
    CHECK(doctest::String(rep.message.c_str()) == doctest::Contains("seed kept"));
  }
  std::vector<Candidate> ranked = seeds;
  std::stable_sort(ranked.begin(), ranked.end(), [](const Candidate& a, const Candidate& b) {
    return a.evaluation.total < b.evaluation.total;
  });
  REQUIRE(r.candidates.size() == ranked.size());
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    CHECK(r.candidates[i].evaluation.feasible);
    CHECK(r.candidates[i].path == ranked[i].path);
    CHECK(r.candidates[i].control_points == ranked[i].control_points);
  }
}

}  // namespace

TEST_CASE("acceptance: a refiner that proposes an infeasible path keeps every seed") {
  const OfferingRefiner straight([](const Candidate& seed) {
    return std::vector<ProposedPoint>{{straight_controls(seed.control_points.size()), ""}};
  });
  // The line crosses the paper's threats: infeasible, and any seed would lose to it unjudged.
  REQUIRE_FALSE(exact(straight_controls(problem().spline.control_points)).feasible);
  check_seeds_kept(plan_with(&straight), "the refined path is infeasible");
}

TEST_CASE("acceptance: a refiner that proposes non-finite points keeps every seed") {
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    CAPTURE(bad);
    const OfferingRefiner broken([bad](const Candidate& seed) {
      Waypoints c = seed.control_points;
      c[1].x() = bad;
      return std::vector<ProposedPoint>{{c, "a broken point"}};
    });
    check_seeds_kept(plan_with(&broken), "non-finite control points");
  }
}

TEST_CASE("acceptance: a refiner that moves the start or the target keeps every seed") {
  // Halfway to the target is a shorter path, and may well be feasible: it is still refused.
  const OfferingRefiner shortcut([](const Candidate& seed) {
    Waypoints c = seed.control_points;
    c.back() = 0.5 * (c.front() + c.back());
    return std::vector<ProposedPoint>{{c, ""}};
  });
  check_seeds_kept(plan_with(&shortcut), "move the start or the target");
}

TEST_CASE("acceptance: a refiner that throws, or proposes nothing, keeps every seed") {
  const ThrowingProposer throwing;
  const PlanResult thrown = plan_with(&throwing);
  check_seeds_kept(thrown, "refinement failed: injected proposal fault; seed kept");
  for (const auto& rep : thrown.refinement->reports) CHECK(rep.status == "failure");

  const OfferingRefiner silent([](const Candidate&) { return std::vector<ProposedPoint>{}; });
  check_seeds_kept(plan_with(&silent), "the solver returned no usable point");
  const OfferingRefiner giving_up([](const Candidate&) { return std::vector<ProposedPoint>{}; },
                                  "the solver gave up");
  check_seeds_kept(plan_with(&giving_up), "the solver gave up; seed kept");
}

TEST_CASE("acceptance: a refiner that proposes a worse path keeps the seeds it does not beat") {
  const PlanResult unrefined = plan_with(nullptr);
  const auto& seeds = unrefined.seeding.candidates;
  REQUIRE(seeds.size() >= 2);
  // The costliest seed's spline, offered for every seed: feasible, and worse than the best.
  const auto worst =
      std::max_element(seeds.begin(), seeds.end(), [](const Candidate& a, const Candidate& b) {
        return a.evaluation.total < b.evaluation.total;
      });
  const Waypoints offer = worst->control_points;
  const Evaluation offered = exact(offer);
  REQUIRE(offered.feasible);
  const double best_seed = unrefined.candidates.front().evaluation.total;
  REQUIRE(offered.total > best_seed);

  const OfferingRefiner worse([&offer](const Candidate&) {
    return std::vector<ProposedPoint>{{offer, "the offer"}};
  });
  const PlanResult r = plan_with(&worse);
  REQUIRE(r.refinement.has_value());
  REQUIRE(r.seeding.candidates.size() == seeds.size());
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    CAPTURE(i);
    const RefineReport& rep = r.refinement->reports[i];
    CAPTURE(rep.message);
    const bool cheaper = offered.total < seeds[i].evaluation.total;
    CHECK(rep.accepted == cheaper);
    CHECK(rep.after == (cheaper ? offered.total : seeds[i].evaluation.total));
    if (!cheaper) CHECK(rep.message == "the refined path is not cheaper by exact Z; seed kept");
  }
  // The best seed stands: the offer is worse than it.
  CHECK(r.candidates.front().evaluation.total == best_seed);
  CHECK(r.candidates.front().path == unrefined.candidates.front().path);
}

TEST_CASE("acceptance: the cheapest feasible point is taken, the solver's own answer on a tie") {
  const PlanResult unrefined = plan_with(nullptr);
  REQUIRE(unrefined.found());
  const Candidate& seed = unrefined.candidates.front();
  // A point that beats the seed: what SLSQP makes of it, through the pipeline.
  const RefinerRegistry registry = builtin_refiner_registry();
  const auto slsqp = registry.create("nlopt:LD_SLSQP", registry.default_options("nlopt:LD_SLSQP"));
  const RefineResult polished = slsqp->refine(problem(), {seed}, RefineBudget{});
  REQUIRE(polished.reports.front().accepted);
  const Waypoints good = polished.candidates.front().control_points;
  const double good_z = polished.candidates.front().evaluation.total;
  const Waypoints line = straight_controls(good.size());
  Waypoints broken = good;
  broken[2].y() = std::numeric_limits<double>::quiet_NaN();
  // A feasible point dearer than `good` (the seed's spline, or the costliest seed's).
  Waypoints dear = seed.control_points;
  for (const auto& c : unrefined.candidates) {
    if (exact(c.control_points).feasible && exact(c.control_points).total > exact(dear).total) {
      dear = c.control_points;
    }
  }
  REQUIRE(exact(dear).feasible);
  REQUIRE(exact(dear).total > good_z);

  struct Case {
    std::vector<ProposedPoint> points;
    std::string message;
  };
  const Case cases[] = {
      {{{line, "the last iterate"}, {good, "the best iterate"}},
       "accepted (the best iterate, not the last iterate, which is infeasible)"},
      {{{dear, "the last iterate"}, {good, "the best iterate"}},
       "accepted (the best iterate, not the last iterate, which is costlier)"},
      {{{broken, "the last iterate"}, {good, "the best iterate"}},
       "accepted (the best iterate, not the last iterate, which is not finite)"},
      {{{good, "the last iterate"}, {good, "the best iterate"}}, "accepted"},  // a tie
      {{{line, ""}, {good, ""}}, "accepted"},  // unnamed points are not named
      {{{good, "the last iterate"}, {dear, "the best iterate"}}, "accepted"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.message);
    const OfferingRefiner offering([&c](const Candidate&) { return c.points; });
    const RefineResult r = offering.refine(problem(), {seed}, RefineBudget{});
    const RefineReport& rep = r.reports.front();
    CHECK(rep.accepted);
    CHECK(rep.message == c.message);
    CHECK(rep.after == good_z);
    CHECK(rep.status == "success");
    CHECK(rep.iterations == 1);
    CHECK(r.candidates.front().control_points == good);
    CHECK(r.candidates.front().evaluation.total == good_z);
    CHECK(r.candidates.front().route == rep.route_after);
  }
  // The solver's own words lead the report.
  const OfferingRefiner stopped(
      [&good](const Candidate&) {
        return std::vector<ProposedPoint>{{good, ""}};
      },
      "the solver stopped early");
  CHECK(stopped.refine(problem(), {seed}, RefineBudget{}).reports.front().message ==
        "the solver stopped early; accepted");
}
