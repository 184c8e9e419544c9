// `sprout batch make`, `run` and `status` with the real binary (docs/batch.md): a manifest made
// deterministically, refused whole when a line is bad, tasks selected by shard, index or Slurm's
// environment, results equal to `sprout plan`'s, resumed without redoing a task, and failures
// recorded while the batch goes on.
#include <doctest/doctest.h>
#include <sys/stat.h>

#include <set>

#include "batch_fixtures.hpp"
#include "cli_runner.hpp"

using namespace sprout::test;
namespace fs = std::filesystem;

namespace {

std::string in(const TempDir& dir, const std::string& name) {
  return quoted(dir.file(name).string());
}

json task_of(const TempDir& dir, const std::string& out, const std::string& id) {
  return parse_json(read_text(dir.file(out) / "tasks" / (id + ".json"))).at("task");
}

}  // namespace

TEST_CASE("batch make: the cartesian product, in a fixed order, ids from the fields") {
  const TempDir dir;
  dir.write("s.json", read_text(SPROUT_SOURCE_DIR "/examples/scenarios/paper.json"));
  const std::string args =
      "batch make --scenarios paper,s.json --seeders mspgpp,pso --seeds 1-3 --refine "
      "none,nlopt:LD_MMA --iterations 7 --set k1=2";
  const Run r = run_sprout(dir, args);
  check_clean(r);
  REQUIRE(r.code == 0);
  const auto lines = lines_of(r.out);
  REQUIRE(lines.size() == 2 * 2 * 2 * 3);
  const json first = parse_json(lines.front());
  CHECK(first.at("id") == "paper_mspgpp_none_s1");
  CHECK(first.at("iterations") == 7);
  CHECK(first.at("set") == json::array({"k1=2"}));
  CHECK(parse_json(lines[1]).at("seed") == 2);                 // seeds vary fastest
  CHECK(parse_json(lines[3]).at("refine") == "nlopt:LD_MMA");  // then the refiner
  CHECK(parse_json(lines[3]).at("id") == "paper_mspgpp_nlopt-LD_MMA_s1");
  CHECK(parse_json(lines[6]).at("seeder") == "pso");            // then the seeder
  CHECK(parse_json(lines[12]).at("id") == "s_mspgpp_none_s1");  // scenario-major
  std::set<std::string> ids;
  for (const auto& line : lines) ids.insert(parse_json(line).at("id").get<std::string>());
  CHECK(ids.size() == lines.size());
  CHECK(run_sprout(dir, args).out == r.out);  // the same options, the same file
  // --out FILE writes the same text.
  CHECK(run_sprout(dir, args + " --out " + in(dir, "m.jsonl")).code == 0);
  CHECK(read_text(dir.file("m.jsonl")) == r.out);
  check_bad_input(run_sprout(dir, "batch make --seeds 3-1"), {"--seeds", "backwards"});
  check_bad_input(run_sprout(dir, "batch make --seeds 1,x"), {"--seeds"});
  check_bad_input(run_sprout(dir, "batch make --scenarios a/s.json,b/s.json"), {"--scenarios"});
}

TEST_CASE("batch run: a bad manifest line is refused before anything runs, naming line and field") {
  const TempDir dir;
  const std::string good = task_line("good", "mspgpp", 1);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{\"id\": \"x\", \"scenario\": \"paper\", \"colour\": 3}", "colour"},
      {"{\"id\": \"x\", \"scenario\": \"paper\", \"seed\": \"1\"}", "seed"},
      {"{\"id\": \"x\", \"scenario\": \"paper\", \"iterations\": -5}", "iterations"},
      {"{\"id\": \"x\", \"scenario\": \"paper\", \"seeder\": \"nosuch\"}", "seeder"},
      {"{\"id\": \"x\", \"scenario\": \"paper\", \"refine\": \"nosuch\"}", "refine"},
      {"{\"id\": \"x\", \"scenario\": \"paper\", \"set\": [\"nosuch=1\"]}", "set"},
      {"{\"id\": \"x\", \"scenario\": \"paper\", \"weights\": {\"nosuch\": 1}}", "weights"},
      {"{\"id\": \"x\", \"scenario\": \"missing.json\"}", "scenario"},
      {"{\"id\": \"x\", \"scenario\": \"broken.json\"}", "scenario"},
      {"{\"id\": \"x/y\", \"scenario\": \"paper\"}", "id"},
      {"{\"scenario\": \"paper\"}", "id"},
      {"{\"id\": \"good\", \"scenario\": \"paper\"}", "id"},  // a second "good"
      {"{\"id\": \"x\", \"scenario\": \"paper\"", "not valid JSON"},
  };
  dir.write("broken.json", "{\"threats\": 7}");
  for (const auto& bad : cases) {
    const std::string& line = bad.first;
    const std::string& field = bad.second;
    CAPTURE(line);
    // Line 3: after a comment and a good task.
    dir.write("tasks.jsonl", "# tasks\n" + good + line + "\n" + task_line("after", "pso", 1));
    const Run r =
        run_sprout(dir, "batch run " + in(dir, "tasks.jsonl") + " --out " + in(dir, "out"));
    check_bad_input(r, {"tasks.jsonl line 3: " + field + ":"});
    CHECK_FALSE(fs::exists(dir.file("out")));  // nothing run, nothing written
  }
  check_bad_input(
      run_sprout(dir, "batch run " + in(dir, "none.jsonl") + " --out " + in(dir, "out")),
      {"manifest", "none.jsonl"});
  CHECK_FALSE(fs::exists(dir.file("out")));
}

TEST_CASE("batch run: --skip-invalid records bad lines as failures and runs the rest") {
  const TempDir dir;
  dir.write("tasks.jsonl",
            task_line("a", "mspgpp", 1) +
                "{\"id\": \"b\", \"scenario\": \"paper\", \"seeder\": \"nosuch\"}\n" +
                "not json\n" + task_line("c", "pso", 1));
  const Run r = run_sprout(
      dir, "batch run " + in(dir, "tasks.jsonl") + " --out " + in(dir, "out") + " --skip-invalid");
  check_clean(r);
  CHECK(r.code == 0);
  CHECK(result_files(dir.file("out")) ==
        std::vector<std::string>{"a.json", "b.json", "c.json", "line@3.json"});
  const json b = task_of(dir, "out", "b");
  CHECK(b.at("status") == "failed");
  CHECK(b.at("exit_code") == 2);
  CHECK(b.at("line") == 2);
  CHECK(contains(b.at("reason").get<std::string>(), "seeder"));
  CHECK(task_of(dir, "out", "line@3").at("exit_code") == 2);
  CHECK(task_of(dir, "out", "c").at("status") == "done");
  const Run s = run_sprout(dir, "batch status " + in(dir, "out"));
  CHECK(s.code == 1);
  CHECK(contains(s.out, "4 tasks: 2 done, 2 failed, 0 missing"));
}

TEST_CASE("batch run: all tasks, a shard, one index, or the Slurm array task's shard") {
  const TempDir dir;
  std::string manifest;
  for (int i = 0; i < 6; ++i) manifest += task_line("t" + std::to_string(i), "mspgpp", i + 1);
  dir.write("tasks.jsonl", "# six tasks\n\n" + manifest);
  const std::string run = "batch run " + in(dir, "tasks.jsonl") + " --quiet --out ";
  const auto names = [](std::initializer_list<int> ids) {
    std::vector<std::string> v;
    for (int i : ids) v.push_back("t" + std::to_string(i) + ".json");
    return v;
  };
  REQUIRE(run_sprout(dir, run + in(dir, "index") + " --index 4").code == 0);
  CHECK(result_files(dir.file("index")) == names({4}));
  REQUIRE(run_sprout(dir, run + in(dir, "shard") + " --shard 1/3").code == 0);
  CHECK(result_files(dir.file("shard")) == names({2, 3}));
  // SLURM_ARRAY_TASK_ID 11 of an array 10-12: the second of three shards.
  REQUIRE(run_sprout(dir, run + in(dir, "slurm"),
                     "SLURM_ARRAY_TASK_ID=11 SLURM_ARRAY_TASK_MIN=10 SLURM_ARRAY_TASK_COUNT=3")
              .code == 0);
  CHECK(result_files(dir.file("slurm")) == names({2, 3}));
  // --shard wins over the environment.
  REQUIRE(run_sprout(dir, run + in(dir, "both") + " --shard 2/3",
                     "SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_COUNT=3")
              .code == 0);
  CHECK(result_files(dir.file("both")) == names({4, 5}));
  REQUIRE(run_sprout(dir, run + in(dir, "all") + " --jobs 2").code == 0);
  CHECK(result_files(dir.file("all")) == names({0, 1, 2, 3, 4, 5}));
  CHECK(read_text(dir.file("all/manifest.jsonl")) == read_text(dir.file("tasks.jsonl")));
  CHECK(task_of(dir, "all", "t5").at("line") == 8);
  CHECK(task_of(dir, "all", "t5").at("index") == 5);
  check_bad_input(run_sprout(dir, run + in(dir, "x") + " --index 6"), {"--index"});
  check_bad_input(run_sprout(dir, run + in(dir, "x") + " --shard 3/3"), {"--shard"});
  check_bad_input(run_sprout(dir, run + in(dir, "x") + " --shard 0/2 --index 1"), {"--index"});
  check_bad_input(run_sprout(dir, run + in(dir, "x"), "SLURM_ARRAY_TASK_ID=2"),
                  {"SLURM_ARRAY_TASK_COUNT"});
  // The folder belongs to its manifest: another one is refused.
  dir.write("other.jsonl", task_line("t0", "pso", 9));
  check_bad_input(
      run_sprout(dir, "batch run " + in(dir, "other.jsonl") + " --out " + in(dir, "all")),
      {"--out", "manifest.jsonl", "another manifest"});
  CHECK_FALSE(fs::exists(dir.file("x")));
}

TEST_CASE("batch run: a task's result is the result JSON of sprout plan, plus the task") {
  const TempDir dir;
  dir.write("tasks.jsonl", json{{"id", "p"},
                                {"scenario", "paper"},
                                {"seeder", "pso"},
                                {"seed", 4},
                                {"iterations", 6},
                                {"refine", "nlopt"},
                                {"weights", {{"threat", 2.5}}},
                                {"set", {"swarm=12"}}}
                                   .dump() +
                               "\n");
  REQUIRE(
      run_sprout(dir, "batch run " + in(dir, "tasks.jsonl") + " --out " + in(dir, "out")).code ==
      0);
  const Run plan = run_sprout(dir,
                              "plan paper --seeder pso --seed 4 --iterations 6 --refine nlopt "
                              "--weight threat=2.5 --set swarm=12 --quiet --out " +
                                  in(dir, "plan.json"));
  REQUIRE(plan.code == 0);
  json task = parse_json(read_text(dir.file("out/tasks/p.json")));
  json expected = parse_json(read_text(dir.file("plan.json")));
  const json record = task.at("task");
  CHECK(record.at("id") == "p");
  CHECK(record.at("status") == "done");
  CHECK(record.at("exit_code") == 0);
  CHECK(record.at("line") == 1);
  CHECK_FALSE(record.at("host").get<std::string>().empty());
  const std::string start = record.at("start"), end = record.at("end");
  CHECK(start.size() == 24);  // 2026-12-18T07:20:01.123Z
  CHECK(start.back() == 'Z');
  CHECK(start <= end);
  task.erase("task");
  // Everything that depends on the clock is in timing_ms (plan_json.hpp).
  task.erase("timing_ms");
  expected.erase("timing_ms");
  CHECK(task == expected);
  CHECK(task.at("weights").at("threat") == 2.5);
}

TEST_CASE("batch run: a rerun skips the tasks with a result and runs the rest") {
  const TempDir dir;
  std::string manifest;
  for (int i = 0; i < 4; ++i) manifest += task_line("t" + std::to_string(i), "mspgpp", i + 1);
  dir.write("tasks.jsonl", manifest);
  const std::string run = "batch run " + in(dir, "tasks.jsonl") + " --out " + in(dir, "out");
  REQUIRE(run_sprout(dir, run + " --index 1").code == 0);
  const fs::path first = dir.file("out/tasks/t1.json");
  const std::string text = read_text(first);
  struct stat before {};
  REQUIRE(stat(first.c_str(), &before) == 0);
  // A result cut short by a lost node parses not: it is run again.
  dir.write("out/tasks/t2.json", "{\"task\": {\"sta");
  const Run r = run_sprout(dir, run);
  check_clean(r);
  REQUIRE(r.code == 0);
  CHECK(contains(r.err, "3 done, 0 failed, 0 invalid, 1 already there"));
  struct stat after {};
  REQUIRE(stat(first.c_str(), &after) == 0);
  CHECK(after.st_ino == before.st_ino);  // not rewritten: not run again
  CHECK(read_text(first) == text);
  CHECK(task_of(dir, "out", "t2").at("status") == "done");
  const Run again = run_sprout(dir, run);
  CHECK(contains(again.err, "0 done, 0 failed, 0 invalid, 4 already there"));
  CHECK(run_sprout(dir, "batch status " + in(dir, "out")).code == 0);
}

TEST_CASE("batch run: a plan that fails is recorded with its reason, and the batch goes on") {
  const TempDir dir;
  const std::string walled = write_walled_scenario(dir);
  dir.write("tasks.jsonl", task_line("a", "mspgpp", 1) +
                               task_line("walled", "mspgpp", 1, 5, "none", "walled.json") +
                               task_line("c", "mspgpp", 2));
  const std::string run = "batch run " + in(dir, "tasks.jsonl") + " --out " + in(dir, "out");
  const Run r = run_sprout(dir, run + " --jobs 2");
  check_clean(r);
  CHECK(r.code == 0);  // every task has its record; status tells done from failed
  const json failed = parse_json(read_text(dir.file("out/tasks/walled.json")));
  CHECK(failed.at("task").at("status") == "failed");
  CHECK(failed.at("task").at("exit_code") == 1);  // sprout plan's exit code for it
  CHECK(failed.at("status") == "no feasible path");
  CHECK_FALSE(failed.at("task").at("reason").get<std::string>().empty());
  CHECK(task_of(dir, "out", "a").at("status") == "done");
  CHECK(task_of(dir, "out", "c").at("status") == "done");
  const Run status = run_sprout(dir, "batch status " + in(dir, "out"));
  CHECK(status.code == 1);
  CHECK(contains(status.out, "3 tasks: 2 done, 1 failed, 0 missing"));
  CHECK(contains(status.out, "failed: walled"));
  // A rerun leaves the failure; --retry-failed runs it again (and it fails again).
  const std::string start = task_of(dir, "out", "walled").at("start");
  CHECK(contains(run_sprout(dir, run).err, "3 already there"));
  CHECK(task_of(dir, "out", "walled").at("start") == start);
  CHECK(contains(run_sprout(dir, run + " --retry-failed").err, "0 done, 1 failed"));
  fs::remove(dir.file("out/tasks/c.json"));
  const Run missing = run_sprout(dir, "batch status " + in(dir, "out") + " --json");
  CHECK(missing.code == 1);
  const json counts = parse_json(missing.out);
  CHECK(counts.at("done") == 1);
  CHECK(counts.at("failed") == 1);
  CHECK(counts.at("missing") == 1);
  CHECK(counts.at("missing_ids") == json::array({"c"}));
  check_bad_input(run_sprout(dir, "batch status " + in(dir, "nowhere")), {"manifest.jsonl"});
}
