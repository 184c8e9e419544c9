// The Pareto run one generation at a time: watching it changes nothing, the run reports each
// generation, a stop request ends it with the front reached, and `sprout pareto`
// stopped by a signal writes that front, marked interrupted, with exit 128 + the signal.
#include <doctest/doctest.h>
#include <signal.h>

#include "background_sprout.hpp"
#include "pagmo_fixtures.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/pagmo/pareto_front.hpp"

using namespace sprout;
using namespace sprout::pagmo_adapter;

TEST_CASE("pareto progress: a run watched by a RunControl is the run without one") {
  for (const char* algorithm : {"nsga2", "moead"}) {
    CAPTURE(algorithm);
    const ParetoRequest request{algorithm, 32, 12, 7, false};
    const ParetoResult plain = pareto_front(test::paper_problem(), request);
    RunControl control;
    const ParetoResult watched = pareto_front(test::paper_problem(), request, &control);
    CHECK(plain.generations == 12);
    CHECK_FALSE(plain.interrupted);
    CHECK(plain.evaluations == 32 * 13);  // the start, then 12 generations
    REQUIRE_FALSE(plain.front.empty());
    REQUIRE(watched.front.size() == plain.front.size());
    for (std::size_t i = 0; i < plain.front.size(); ++i) {
      CHECK(watched.front[i].control_points == plain.front[i].control_points);
    }
  }
}

TEST_CASE("pareto progress: each generation is reported with the least feasible Z") {
  RunControl control;
  const ParetoResult r = pareto_front(test::paper_problem(), {"nsga2", 32, 6, 4, false}, &control);
  REQUIRE_FALSE(r.front.empty());
  std::size_t reports = 0;
  const Progress p = control.latest(&reports);
  CHECK(reports == 6);
  CHECK(p.stage == "pareto");
  CHECK(p.step == 6);
  CHECK(p.steps == 6);
  // The population's least Z of a feasible member is the front's weighted-sum optimum's Z.
  CHECK(p.best == doctest::Approx(r.front[r.weighted_optimum].evaluation.total).epsilon(1e-12));
}

TEST_CASE("pareto progress: a stop request ends the run with the front reached") {
  RunControl control;
  control.request_stop();
  const ParetoResult r = pareto_front(test::paper_problem(), {"nsga2", 32, 50, 4, false}, &control);
  CHECK(r.interrupted);
  CHECK(r.generations == 0);
  CHECK(r.evaluations == 32);  // the initial population only
  CHECK(r.population == 32);
}

TEST_CASE("pareto progress: SIGINT and SIGTERM stop sprout pareto, which writes its front") {
  for (const int signal : {SIGINT, SIGTERM}) {
    CAPTURE(signal);
    const test::TempDir dir;
    const std::string out = dir.file("front").string();
    test::BackgroundSprout run(
        dir, {"pareto", "paper", "--generations", "1000000", "--progress", "--out", out});
    REQUIRE(run.wait_for_stderr("generation ", 120));
    run.send(signal);
    const int code = run.wait();
    const std::string err = run.stderr_text();
    CAPTURE(err);
    CHECK(code == 128 + signal);
    CHECK(test::contains(err, "interrupted after generation "));
    const auto doc = test::parse_json(test::read_text(dir.file("front/front.json")));
    CHECK(doc.at("interrupted") == true);
    const auto run_generations = doc.at("generations_run").get<std::size_t>();
    CHECK(run_generations >= 1);
    CHECK(run_generations < 1000000);
    CHECK(test::contains(test::read_text(dir.file("front/pareto.svg")), "</svg>"));
    for (const auto& entry : std::filesystem::directory_iterator(dir.file("front"))) {
      CAPTURE(entry.path().string());
      CHECK_FALSE(test::contains(entry.path().filename().string(), ".tmp"));  // no partial file
    }
  }
}
