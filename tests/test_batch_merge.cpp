// `sprout batch merge` with the real binary (docs/batch.md, "merge"): the table does not depend
// on how the batch ran (one job, two, three shards), its summaries are bench's for the same
// runs, and its OMPL log builds OMPL's benchmark database.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>

#include "batch_fixtures.hpp"
#include "cli_runner.hpp"
#include "sprout/base/version.hpp"

using namespace sprout::test;
namespace fs = std::filesystem;

namespace {

std::string in(const TempDir& dir, const std::string& name) {
  return quoted(dir.file(name).string());
}

// 12 tasks: paper x {mspgpp, gwo} x {none, nlopt} x seeds 1-3, at 8 iterations (cheap seeders:
// refinement is most of the time); made by
// `sprout batch make`, run into DIR/one with one job; merged into one.csv and one.json.
struct Campaign {
  TempDir dir;
  std::string manifest;
  Campaign() {
    manifest = in(dir, "tasks.jsonl");
    REQUIRE(run_sprout(dir,
                       "batch make --scenarios paper --seeders mspgpp,gwo --seeds 1-3 "
                       "--refine none,nlopt --iterations 8 --out " +
                           manifest)
                .code == 0);
    REQUIRE(run_sprout(dir, "batch run " + manifest + " --quiet --jobs 1 --out " + in(dir, "one"))
                .code == 0);
    merge("one");
  }
  void merge(const std::string& name) {
    const Run r =
        run_sprout(dir, "batch merge " + in(dir, name) + " --out " + in(dir, name + ".csv") +
                            " --json " + in(dir, name + ".json"));
    check_clean(r);
    REQUIRE(r.code == 0);
  }
  std::string csv(const std::string& name) const { return read_text(dir.file(name + ".csv")); }
};

}  // namespace

TEST_CASE("batch merge: one row per task, the same table from one job, two jobs and 3 shards") {
  Campaign c;
  const std::string one = c.csv("one");
  const auto rows = lines_of(one);
  REQUIRE(rows.size() == 1 + 12);
  CHECK(rows[0].rfind("line,id,scenario,configuration,seeder,refine,seed,", 0) == 0);
  CHECK(rows[1].rfind("1,paper_mspgpp_none_s1,paper,mspgpp,mspgpp,none,1,8,done,0,true,", 0) == 0);
  CHECK(contains(rows[4], ",mspgpp + nlopt:LD_SLSQP,"));
  REQUIRE(
      run_sprout(c.dir, "batch run " + c.manifest + " --quiet --jobs 2 --out " + in(c.dir, "two"))
          .code == 0);
  for (int i = 0; i < 3; ++i) {
    REQUIRE(run_sprout(c.dir, "batch run " + c.manifest + " --quiet --shard " + std::to_string(i) +
                                  "/3 --out " + in(c.dir, "three"))
                .code == 0);
  }
  c.merge("two");
  c.merge("three");
  CHECK(without_seconds(c.csv("two")) == without_seconds(one));
  CHECK(without_seconds(c.csv("three")) == without_seconds(one));
  CHECK(without_seconds(one) != one);  // the times were there, and only they went
  check_bad_input(run_sprout(c.dir, "batch merge " + in(c.dir, "one") + " --json -"),
                  {"--json", "CSV"});
  check_bad_input(run_sprout(c.dir, "batch merge " + in(c.dir, "nowhere")), {"manifest.jsonl"});
  // A task missing from the folder is a row marked missing, and the summary says so.
  fs::remove(c.dir.file("three/tasks/paper_gwo_none_s2.json"));
  c.merge("three");
  const auto three = lines_of(c.csv("three"));
  REQUIRE(three.size() == 13);
  CHECK(contains(three[8], "paper_gwo_none_s2,paper,gwo,gwo,none,2,8,missing,,"));
  const json merged = parse_json(read_text(c.dir.file("three.json")));
  CHECK(merged.at("tasks").at("missing") == 1);
  for (const auto& s : merged.at("summaries")) {
    if (s.at("configuration") == "gwo") {
      CHECK(s.at("missing") == 1);
      CHECK(s.at("runs") == 2);
    }
  }
}

TEST_CASE("batch merge: the summaries are bench's for the same runs") {
  Campaign c;
  const Run bench = run_sprout(c.dir,
                               "bench paper --seeders mspgpp,gwo --runs 3 --iterations 8 "
                               "--seed 1 --refine nlopt --json --quiet");
  REQUIRE(bench.code == 0);
  const json b = parse_json(bench.out).at("summaries");
  const json m = parse_json(read_text(c.dir.file("one.json"))).at("summaries");
  REQUIRE(m.size() == 4);
  REQUIRE(b.size() == 4);
  std::size_t compared = 0;
  for (const auto& bs : b) {
    for (const auto& ms : m) {
      if (ms.at("configuration") != bs.at("seeder")) continue;
      CAPTURE(ms.at("configuration"));
      ++compared;
      CHECK(ms.at("scenario") == bs.at("scenario"));
      for (const char* key :
           {"runs", "feasible_runs", "best", "median", "worst", "median_iterations_to_1pct"}) {
        CAPTURE(key);
        CHECK(ms.at(key) == bs.at(key));
      }
      const bool refined = contains(ms.at("configuration").get<std::string>(), "+");
      if (!refined) CHECK(ms.at("median_evaluations") == bs.at("median_evaluations"));
      CHECK(ms.at("median_history").size() == bs.at("median_history").size());
      CHECK(ms.at("median_history") == bs.at("median_history"));
    }
  }
  CHECK(compared == 4);
}

TEST_CASE(
    "batch merge: --ompl-log builds OMPL's benchmark database with ompl_benchmark_statistics") {
  const char* tool = "/usr/bin/ompl_benchmark_statistics";
  if (!fs::exists(tool) || std::system("python3 -c 'import sqlite3' 2>/dev/null") != 0) {
    MESSAGE("SKIPPED: " << tool << " or python3's sqlite3 is not installed (Debian: ompl-demos)");
    return;
  }
  Campaign c;
  const std::string walled = write_walled_scenario(c.dir);
  // A second scenario, with a failed plan: a second log, and a run not solved.
  c.dir.write("two.jsonl", task_line("a", "mspgpp", 1, 8) + task_line("b", "gwo", 2, 8) +
                               task_line("w", "mspgpp", 1, 8, "none", "walled.json"));
  REQUIRE(run_sprout(c.dir,
                     "batch run " + in(c.dir, "two.jsonl") + " --quiet --out " + in(c.dir, "mixed"))
              .code == 0);
  REQUIRE(run_sprout(c.dir, "batch merge " + in(c.dir, "one") + " --out " + in(c.dir, "x.csv") +
                                " --ompl-log " + in(c.dir, "one.log"))
              .code == 0);
  REQUIRE(run_sprout(c.dir, "batch merge " + in(c.dir, "mixed") + " --out " + in(c.dir, "y.csv") +
                                " --ompl-log " + in(c.dir, "mixed.log"))
              .code == 0);
  // One experiment per file: the mixed batch has one per scenario.
  REQUIRE(fs::exists(c.dir.file("mixed-paper.log")));
  REQUIRE(fs::exists(c.dir.file("mixed-walled_json.log")));
  const std::string db = c.dir.file("runs.db").string();
  const std::string command = std::string(tool) + " " + in(c.dir, "one.log") + " " +
                              in(c.dir, "mixed-paper.log") + " " +
                              in(c.dir, "mixed-walled_json.log") + " -d " + quoted(db) + " >" +
                              in(c.dir, "ompl.txt") + " 2>&1";
  const int status = std::system(command.c_str());
  CAPTURE(read_text(c.dir.file("ompl.txt")));
  REQUIRE(status == 0);
  // The database, read with Python's sqlite3: experiments, planners and runs as written.
  c.dir.write("check.py",
              "import sqlite3, sys\n"
              "c = sqlite3.connect(sys.argv[1])\n"
              "q = lambda s: c.execute(s).fetchall()\n"
              "print(q('SELECT name, version, tasks FROM experiments ORDER BY id'))\n"
              "print(q('SELECT name FROM plannerConfigs ORDER BY id'))\n"
              "print(q('SELECT count(*), sum(solved) FROM runs'))\n"
              "print(q('SELECT count(*) FROM runs WHERE cost IS NULL'))\n"
              "print(', '.join('(%d, %.6f)' % r for r in q(\"SELECT r.seed, r.cost FROM runs r "
              "JOIN plannerConfigs p ON r.plannerid = p.id WHERE r.experimentid = 1 AND "
              "p.name = 'gwo' ORDER BY r.seed\")))\n");
  const std::string check =
      "python3 " + in(c.dir, "check.py") + " " + quoted(db) + " >" + in(c.dir, "db.txt") + " 2>&1";
  REQUIRE(std::system(check.c_str()) == 0);
  const auto lines = lines_of(read_text(c.dir.file("db.txt")));
  CAPTURE(read_text(c.dir.file("db.txt")));
  REQUIRE(lines.size() == 5);
  const std::string v = std::string("'sprout ") + sprout::kVersion + "'";
  CHECK(lines[0] ==
        "[('paper', " + v + ", 12), ('paper', " + v + ", 2), ('walled.json', " + v + ", 1)]");
  CHECK(lines[1] ==
        "[('mspgpp',), ('mspgpp + nlopt:LD_SLSQP',), ('gwo',), ('gwo + nlopt:LD_SLSQP',)]");
  CHECK(lines[2] == "[(15, 14)]");  // 12 + 2 + 1 runs, the walled one not solved
  CHECK(lines[3] == "[(1,)]");
  // gwo's costs are the CSV's totals (to its 6 decimals).
  std::string expected;
  for (const auto& row : lines_of(c.csv("one"))) {
    if (!contains(row, ",paper,gwo,gwo,none,")) continue;
    std::vector<std::string> f;
    std::string field;
    for (char ch : row + ",") {
      if (ch == ',') {
        f.push_back(field);
        field.clear();
      } else {
        field += ch;
      }
    }
    char pair[64];
    std::snprintf(pair, sizeof pair, "%s(%s, %.6f)", expected.empty() ? "" : ", ", f[6].c_str(),
                  std::stod(f[11]));
    expected += pair;
  }
  CHECK(lines[4] == expected);
}
