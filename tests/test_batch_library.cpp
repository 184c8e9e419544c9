// The parts of `sprout batch` below the command line (lib/sprout/batch/): which tasks a shard or
// a Slurm array task runs, how a manifest's lines are read, and the result folder's files.
#include <doctest/doctest.h>
#include <unistd.h>

#include <map>
#include <set>

#include "cli_runner.hpp"  // lines_of
#include "sprout/base/input_error.hpp"
#include "sprout/batch/manifest.hpp"
#include "sprout/batch/merge_table.hpp"
#include "sprout/batch/result_store.hpp"
#include "sprout/batch/task_selection.hpp"
#include "test_support.hpp"

using namespace sprout;

TEST_CASE("batch shards: N shards cover every task once, in contiguous blocks of near-equal size") {
  for (std::size_t n = 0; n <= 40; ++n) {
    for (std::size_t count = 1; count <= 12; ++count) {
      CAPTURE(n);
      CAPTURE(count);
      std::size_t next = 0, smallest = n, largest = 0;
      for (std::size_t i = 0; i < count; ++i) {
        const TaskRange r = shard_range(n, {i, count});
        CHECK(r.first == next);  // contiguous, in order, no gap and no overlap
        CHECK(r.first <= r.last);
        CHECK(r.first == i * n / count);
        next = r.last;
        smallest = std::min(smallest, r.last - r.first);
        largest = std::max(largest, r.last - r.first);
      }
      CHECK(next == n);
      CHECK(largest - smallest <= 1);
    }
  }
}

TEST_CASE("batch shards: --shard I/N is read strictly") {
  const Shard s = parse_shard("2/5");
  CHECK(s.index == 2);
  CHECK(s.count == 5);
  for (const char* bad :
       {"", "2", "/5", "2/", "5/5", "6/5", "0/0", "-1/3", "1/3x", "a/b", "1//3"}) {
    CAPTURE(bad);
    CHECK_THROWS_AS(parse_shard(bad), InputError);
  }
}

TEST_CASE("batch shards: a Slurm array task is shard ID - MIN of COUNT") {
  std::map<std::string, std::string> env;
  const auto lookup = [&env](const char* name) -> const char* {
    const auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  };
  CHECK_FALSE(shard_from_slurm(lookup).has_value());  // not a Slurm array task
  env = {
      {"SLURM_ARRAY_TASK_ID", "5"}, {"SLURM_ARRAY_TASK_MIN", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}};
  auto s = shard_from_slurm(lookup);
  REQUIRE(s.has_value());
  CHECK(s->index == 2);
  CHECK(s->count == 4);
  env.erase("SLURM_ARRAY_TASK_MIN");  // MIN defaults to 0
  env["SLURM_ARRAY_TASK_ID"] = "1";
  s = shard_from_slurm(lookup);
  REQUIRE(s.has_value());
  CHECK(s->index == 1);
  env["SLURM_ARRAY_TASK_ID"] = "4";  // outside an array of 4 from 0
  CHECK_THROWS_AS(shard_from_slurm(lookup), InputError);
  env["SLURM_ARRAY_TASK_ID"] = "x";
  CHECK_THROWS_AS(shard_from_slurm(lookup), InputError);
  env["SLURM_ARRAY_TASK_ID"] = "1";
  env.erase("SLURM_ARRAY_TASK_COUNT");
  CHECK_THROWS_AS(shard_from_slurm(lookup), InputError);
}

TEST_CASE("batch manifest: lines, task indices, comments, ids and the errors of each line") {
  const std::string text =
      "# a comment\n"
      "{\"id\": \"a\", \"scenario\": \"paper\", \"seed\": 3, \"set\": [\"k1=2\"], "
      "\"weights\": {\"threat\": 2}}\n"
      "\n"
      "   # an indented comment\n"
      "{\"id\": \"a\", \"scenario\": \"paper\"}\n"
      "{\"scenario\": \"paper\"}\n"
      "{\"id\": \"b\", \"scenario\": \"paper\", \"seed\": \"3\"}\n"
      "{\"id\": \"c\", \"scenario\": \"paper\", \"colour\": 1}\n"
      "[1, 2]\n"
      "{\"id\": \"d\", \"scenario\": \"no-such-file.json\"}\n"
      "{\"id\": \"e/f\", \"scenario\": \"paper\"}\n";
  const Manifest m = parse_manifest(text, ".");
  REQUIRE(m.entries.size() == 8);
  const std::vector<std::size_t> lines = {2, 5, 6, 7, 8, 9, 10, 11};
  for (std::size_t i = 0; i < m.entries.size(); ++i) {
    CHECK(m.entries[i].line == lines[i]);
    CHECK(m.entries[i].index == i);
  }
  REQUIRE(m.entries[0].task.has_value());
  const BatchTask& t = *m.entries[0].task;
  CHECK(t.seed == 3);
  CHECK(t.seeder == "mspgpp");  // sprout plan's defaults
  CHECK(t.refine == "nlopt");
  CHECK(t.iterations == 200);
  CHECK(t.settings == std::vector<std::string>{"k1=2"});
  REQUIRE(t.weights.size() == 1);
  CHECK(t.weights[0].first == "threat");
  CHECK(m.entries[0].key == "a");
  const std::vector<std::string> fields = {"id", "id", "seed", "colour", "line", "scenario", "id"};
  for (std::size_t i = 1; i < m.entries.size(); ++i) {
    CAPTURE(i);
    REQUIRE(m.entries[i].error.has_value());
    CHECK(m.entries[i].error->field == fields[i - 1]);
    CHECK_FALSE(m.entries[i].task.has_value());
  }
  // A line without a usable id gets a key no id can be.
  CHECK(m.entries[1].key == "line@5");
  CHECK(m.entries[2].key == "line@6");
  CHECK(m.entries[3].key == "b");
  CHECK(first_invalid(m) == &m.entries[1]);
  CHECK(valid_task_id("paper_mspgpp_none_s1"));
  CHECK(valid_task_id("a.b-c_D9"));
  for (const char* bad : {"", ".", "..", "a b", "a/b", "a@b", "ä"}) CHECK_FALSE(valid_task_id(bad));
}

TEST_CASE("batch manifest: a scenario file is found relative to the manifest's folder") {
  const test::TempDir dir;
  std::filesystem::create_directories(dir.file("sub/scenarios"));
  dir.write("sub/scenarios/s.json", "{}");
  dir.write("sub/tasks.jsonl", "{\"id\": \"a\", \"scenario\": \"scenarios/s.json\"}\n");
  const Manifest m = read_manifest(dir.file("sub/tasks.jsonl"));
  REQUIRE(m.entries.size() == 1);
  REQUIRE(m.entries[0].task.has_value());
  CHECK(m.entries[0].task->scenario == "scenarios/s.json");
  CHECK(std::filesystem::equivalent(m.entries[0].task->scenario_source,
                                    dir.file("sub/scenarios/s.json")));
  CHECK_THROWS_AS(read_manifest(dir.file("none.jsonl")), InputError);
}

TEST_CASE("batch results: written whole, read back only when they are a task's record") {
  const test::TempDir dir;
  const auto file = dir.file("r.json");
  CHECK(read_stored_result(file).state == StoredResult::State::missing);
  write_file_whole(file, "{\"task\": {\"status\": \"done\"}, \"cost\": 1}\n");
  CHECK(read_stored_result(file).state == StoredResult::State::done);
  write_file_whole(file, "{\"task\": {\"status\": \"failed\"}}");
  CHECK(read_stored_result(file).state == StoredResult::State::failed);
  // Cut short, from something else, or of another status: run again.
  for (const char* text : {"{\"task\": {\"status\": \"do", "{\"cost\": 1}", "[]",
                           "{\"task\": {\"status\": \"running\"}}", ""}) {
    write_file_whole(file, text);
    CHECK(read_stored_result(file).state == StoredResult::State::missing);
  }
  // Only the file itself is left: no temporary beside it.
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    CAPTURE(e.path().string());
    ++files;
  }
  CHECK(files == 1);
  // A dead process's temporary goes, a live one's stays.
  const std::string host = host_name();
  dir.write(".r.json.tmp-" + host + "-999999999-0", "partial");
  dir.write(".r.json.tmp-" + host + "-" + std::to_string(::getpid()) + "-7", "mine");
  dir.write(".r.json.tmp-otherhost-999999999-0", "another host's");
  remove_stale_temporaries(dir.path(), host);
  CHECK_FALSE(std::filesystem::exists(dir.file(".r.json.tmp-" + host + "-999999999-0")));
  CHECK(std::filesystem::exists(
      dir.file(".r.json.tmp-" + host + "-" + std::to_string(::getpid()) + "-7")));
  CHECK(std::filesystem::exists(dir.file(".r.json.tmp-otherhost-999999999-0")));
}

TEST_CASE("batch merge table: a reason with commas and quotes stays one CSV field") {
  MergeTable table;
  MergeRow row;
  row.line = 3;
  row.key = "a";
  row.scenario = "dir/with,comma.json";
  row.configuration = "mspgpp";
  row.seeder = "mspgpp";
  row.refine = "none";
  row.status = "failed";
  row.exit_code = 2;
  row.reason = "line 3: set: \"k1\", not known";
  table.rows.push_back(row);
  const auto lines = test::lines_of(merge_csv(table));
  REQUIRE(lines.size() == 2);
  CHECK(lines[1] ==
        "3,a,\"dir/with,comma.json\",mspgpp,mspgpp,none,0,0,failed,2,,,,,,,,,,"
        "\"line 3: set: \"\"k1\"\", not known\"");
  const nlohmann::json j = merge_json(table);
  CHECK(j.at("rows").at(0).at("reason") == row.reason);
  CHECK_FALSE(j.at("rows").at(0).contains("feasible"));  // no plan: no plan's fields
}
