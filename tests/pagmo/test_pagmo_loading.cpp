// The `sprout` command loads sprout::pagmo (and with it pagmo, TBB and Boost.Serialization) only
// when it uses it: `sprout list`, `sprout pareto`, a seeder that is not built in. Checked on the
// real `sprout` under LD_DEBUG=files, which reports every shared object the loader maps; this
// test binary links pagmo itself, so it could not tell.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "cli_runner.hpp"

using namespace sprout::test;

namespace {

#ifdef SPROUT_PAGMO_MODULE
constexpr const char* kPagmoModule = SPROUT_PAGMO_MODULE;
#else
constexpr const char* kPagmoModule = nullptr;  // a static build: linked into the command
#endif

#define SPROUT_SKIP_WHEN_PAGMO_IS_LINKED()                                   \
  if (kPagmoModule == nullptr) {                                             \
    MESSAGE("SKIPPED: a static build links sprout::pagmo into the command"); \
    return;                                                                  \
  }

Run run_traced(const TempDir& dir, const std::string& args) {
  return run_sprout(dir, args, "LD_DEBUG=files");
}

bool maps_pagmo(const Run& r) {
  return contains(r.err, "libsprout_pagmo") || contains(r.err, "file=libpagmo.so") ||
         contains(r.err, "file=libtbb.so");
}

// Loaded at run time, from beside libsprout_core (where the build puts it).
bool loads_the_module(const Run& r) {
  return contains(r.err, "file=" + std::string(kPagmoModule) + " [0];  dynamically loaded by");
}

}  // namespace

TEST_CASE("pagmo loading: sprout's own seeders never map pagmo") {
  SPROUT_SKIP_WHEN_PAGMO_IS_LINKED();
  TempDir dir;
  const auto out = quoted(dir.file("out.json").string());
  for (const std::string& args :
       {"plan paper --iterations 10 -q --out " + out,
        "plan paper --seeder pso --iterations 2 --refine none -q --out " + out,
        "bench paper --seeders gwo,rrt --runs 1 --iterations 2 --out " +
            quoted(dir.file("bench").string()),
        std::string("eval paper --straight"), std::string("validate paper")}) {
    CAPTURE(args);
    const Run r = run_traced(dir, args);
    check_clean(r);
    CHECK(r.code == 0);
    // The loader did report: the core is there, so an absence below means something.
    REQUIRE(contains(r.err, "file=libsprout_core.so "));
    CHECK_FALSE(maps_pagmo(r));
  }
}

TEST_CASE("pagmo loading: list, pareto and a pagmo seeder load it from beside the core") {
  SPROUT_SKIP_WHEN_PAGMO_IS_LINKED();
  TempDir dir;
  const Run list = run_traced(dir, "list");
  CHECK(list.code == 0);
  CHECK(contains(list.out, "pagmo:cmaes"));
  CHECK(loads_the_module(list));

  const Run plan = run_traced(dir,
                              "plan paper --seeder pagmo:de --iterations 2 --refine none -q "
                              "--out " +
                                  quoted(dir.file("plan.json").string()));
  check_clean(plan);
  CHECK(plan.code <= 1);  // two generations of DE need not find a feasible path
  CHECK(parse_json(read_text(dir.file("plan.json"))).at("seeder") == "pagmo:de");
  CHECK(loads_the_module(plan));

  const Run pareto = run_traced(
      dir, "pareto --population 8 --generations 1 --out " + quoted(dir.file("front").string()));
  check_clean(pareto);
  CHECK(pareto.code <= 1);
  CHECK(std::filesystem::exists(dir.file("front") / "front.json"));
  CHECK(loads_the_module(pareto));

  // A name sprout's own seeders do not have loads pagmo too, so that the message suggests its
  // seeders, as before.
  check_bad_input(run_sprout(dir, "plan paper --seeder pagmo:cmaez"), {"--seeder", "pagmo:cmaes"});
}
