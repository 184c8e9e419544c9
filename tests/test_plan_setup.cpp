// The plan set-up of the library (sprout/pipeline/plan_setup.hpp): its ranges, the `refine.`
// routing, the refiner alias, and the components and request build_plan makes from names.
#include <doctest/doctest.h>

#include "sprout/pipeline/plan_setup.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"
#include "sprout/report/plan_report.hpp"

using namespace sprout;

namespace {

// The field of the InputError that `work` throws ("" when it throws none).
template <class Work>
std::string failing_field(Work&& work) {
  try {
    work();
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

PlanAssembly build(const PlanSetup& setup) {
  return build_plan(setup, builtin_seeder_registry(), builtin_refiner_registry());
}

}  // namespace

TEST_CASE("plan setup: the defaults are valid and every range names its field") {
  CHECK_NOTHROW(PlanSetup{}.validate());
  const auto field_of = [](auto change) {
    PlanSetup s;
    change(s);
    return failing_field([&] { s.validate(); });
  };
  CHECK(field_of([](PlanSetup& s) { s.iterations = 0; }) == "iterations");
  CHECK(field_of([](PlanSetup& s) { s.iterations = kMaxIterations + 1; }) == "iterations");
  CHECK(field_of([](PlanSetup& s) { s.candidates = kMaxCandidates + 1; }) == "candidates");
  CHECK(field_of([](PlanSetup& s) { s.degree = kMaxDegree + 1; }) == "degree");
  CHECK(field_of([](PlanSetup& s) { s.control_points = 3; }) == "control_points");  // degree 3
  CHECK(field_of([](PlanSetup& s) { s.time_limit = -1; }) == "time_limit");
  CHECK(field_of([](PlanSetup& s) { s.time_limit = kMaxTimeLimit * 2; }) == "time_limit");
  CHECK(field_of([](PlanSetup& s) { s.refine_time_limit = -1; }) == "refine_time_limit");
  CHECK(field_of([](PlanSetup& s) { s.threads = kMaxRefineThreads + 1; }) == "threads");
}

TEST_CASE("plan setup: refine. settings go to the refiner, the rest to the seeder") {
  PlanSetup s;
  s.add_setting("swarm=7");
  s.add_setting("refine.xtol_rel=0.001");
  REQUIRE(s.options.size() == 2);
  CHECK(s.options[0].target == OptionSetting::Target::seeder);
  CHECK(s.options[0].name == "swarm");
  CHECK(s.options[0].value == "7");
  CHECK(s.options[1].target == OptionSetting::Target::refiner);
  CHECK(s.options[1].name == "xtol_rel");
  CHECK(s.options[1].written == "refine.xtol_rel=0.001");
}

TEST_CASE("plan setup: nlopt alone is its SLSQP, none builds no refiner") {
  CHECK(resolve_refiner_alias("nlopt") == "nlopt:LD_SLSQP");
  CHECK(resolve_refiner_alias("ipopt") == "ipopt");
  PlanSetup s;
  const PlanAssembly refined = build(s);
  CHECK(refined.refiner != nullptr);
  CHECK(refined.refiner_method == "nlopt:LD_SLSQP");
  s.refiner = "none";
  const PlanAssembly seeded = build(s);
  CHECK(seeded.refiner == nullptr);
  CHECK(seeded.refiner_method == "none");
}

TEST_CASE("plan setup: build_plan carries the values into the request") {
  PlanSetup s;
  s.seeder = "pso";
  s.seed = 9;
  s.iterations = 40;
  s.candidates = 3;
  s.threads = 2;
  s.control_points = 10;
  const PlanAssembly a = build(s);
  CHECK(a.seeder != nullptr);
  CHECK(a.request.seeding.seed == 9);
  CHECK(a.request.seeding.budget.iterations == 40);
  CHECK(a.request.seeding.candidates == 3);
  CHECK(a.request.threads == 2);
  CHECK(a.spline.control_points == 10);
  const PlanLabels labels = plan_labels(s, a, "paper");
  CHECK(plan_method(labels) == "pso + nlopt:LD_SLSQP");
}

TEST_CASE("plan setup: settings apply in the order given, whoever they are for") {
  PlanSetup s;
  s.refiner = "none";
  s.add_setting("refine.xtol_rel=0.1");
  s.add_setting("no_such_option=1");
  CHECK(failing_field([&] { build(s); }) == "refiner_options");
  PlanSetup named;
  named.set_seeder_option("step", "25");
  named.set_refiner_option("xtol_rel", "0.001");
  const PlanAssembly a = build(named);
  CHECK(a.seeder_options.real("step") == 25);
  CHECK(a.refiner_options.real("xtol_rel") == 0.001);
}

TEST_CASE("plan setup: a bad setting is named by the option that it sets") {
  PlanSetup s;
  s.add_setting("no_such_option=1");
  CHECK(failing_field([&] { build(s); }) == "seeder_options.no_such_option");
  PlanSetup malformed;
  malformed.add_setting("refine.steps");
  CHECK(failing_field([&] { build(malformed); }) == "refiner_options");
  PlanSetup unrefined;
  unrefined.refiner = "none";
  unrefined.add_setting("refine.xtol_rel=0.1");
  try {
    build(unrefined);
    FAIL("a refiner option without a refiner was accepted");
  } catch (const SettingError& e) {
    CHECK(e.field() == "refiner_options");
    CHECK(e.setting() == "refine.xtol_rel=0.1");
  }
}
