// The scripts of `sprout batch slurm` (sprout/batch/slurm_script.hpp): the array's size and
// shards, absolute paths, quoting, and the sbatch options sprout keeps for itself.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "sprout/batch/slurm_script.hpp"
#include "test_support.hpp"

namespace {

using sprout::test::contains;

sprout::SlurmScriptOptions options() {
  sprout::SlurmScriptOptions o;
  o.sprout = "/opt/sprout/bin/sprout";
  o.manifest = "/data/tasks.jsonl";
  o.out = "/data/run";
  o.tasks = 24;
  o.chunk = 3;
  return o;
}

}  // namespace

TEST_CASE("slurm script: ceil(tasks / chunk) elements, each a shard of at most chunk tasks") {
  CHECK(sprout::slurm_array_size(24, 3) == 8);
  CHECK(sprout::slurm_array_size(25, 3) == 9);
  CHECK(sprout::slurm_array_size(1, 3) == 1);
  CHECK(sprout::slurm_array_size(5, 1) == 5);
  CHECK_THROWS_AS(sprout::slurm_array_size(5, 0), std::invalid_argument);
  // Shard I/N of `sprout batch run` is [floor(I n / N), floor((I + 1) n / N)): never more than
  // the chunk, and every task once.
  for (std::size_t tasks = 1; tasks <= 60; ++tasks) {
    for (std::size_t chunk = 1; chunk <= 9; ++chunk) {
      const std::size_t n = sprout::slurm_array_size(tasks, chunk);
      std::size_t covered = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t first = i * tasks / n, end = (i + 1) * tasks / n;
        CHECK(first == covered);
        CHECK(end - first >= 1);
        CHECK(end - first <= chunk);
        covered = end;
      }
      CHECK(covered == tasks);
    }
  }
}

TEST_CASE("slurm script: the array runs `sprout batch run` with absolute paths, logs in DIR") {
  auto o = options();
  const std::string array = sprout::slurm_array_script(o);
  CHECK(array.rfind("#!/bin/bash\n", 0) == 0);
  CHECK(contains(array, "\n#SBATCH --array=0-7\n"));
  CHECK(contains(array, "\n#SBATCH --output=/data/run/slurm/logs/array-%A_%a.out\n"));
  CHECK(contains(array,
                 "\nexec /opt/sprout/bin/sprout batch run /data/tasks.jsonl --out /data/run "
                 "--jobs \"${SLURM_CPUS_PER_TASK:-1}\"\n"));
  o.max_running = 2;
  CHECK(contains(sprout::slurm_array_script(o), "\n#SBATCH --array=0-7%2\n"));

  const std::string merge = sprout::slurm_merge_script(o);
  CHECK(contains(merge, "\n#SBATCH --output=/data/run/slurm/logs/merge-%j.out\n"));
  CHECK(contains(merge,
                 "\nexec /opt/sprout/bin/sprout batch merge /data/run --out "
                 "/data/run/table.csv --json /data/run/table.json --ompl-log "
                 "/data/run/ompl.log\n"));
  CHECK_FALSE(contains(merge, "--array"));
  CHECK(sprout::slurm_array_script_path("/data/run").string() == "/data/run/slurm/array.sbatch");
  CHECK(sprout::slurm_merge_script_path("/data/run").string() == "/data/run/slurm/merge.sbatch");
}

TEST_CASE("slurm script: odd paths are quoted for bash and for #SBATCH, '%' escaped there") {
  auto o = options();
  o.out = "/data/my run%1/it's";
  const std::string array = sprout::slurm_array_script(o);
  CHECK(contains(array, "#SBATCH --output=\"/data/my run%%1/it's/slurm/logs/array-%A_%a.out\"\n"));
  CHECK(contains(array, " --out '/data/my run%1/it'\\''s' "));
  CHECK(sprout::shell_word("plain/path-1.json") == "plain/path-1.json");
  CHECK(sprout::shell_word("") == "''");
  CHECK(sprout::shell_word("$(rm -rf /)") == "'$(rm -rf /)'");
}

TEST_CASE("slurm script: more sbatch options go into both scripts; sprout's own are refused") {
  auto o = options();
  o.sbatch_options = {"--partition=short", "-t", "10", "--comment=two words"};
  const std::string line = "\n#SBATCH --partition=short -t 10 \"--comment=two words\"\n";
  CHECK(contains(sprout::slurm_array_script(o), line));
  CHECK(contains(sprout::slurm_merge_script(o), line));

  for (const char* reserved : {"--array=0-3", "--array", "-a", "-a0-3", "--dependency=afterok:1",
                               "-d", "--output=x", "-o", "--wrap=true", "--parsable"}) {
    CAPTURE(reserved);
    CHECK(sprout::is_reserved_sbatch_option(reserved));
    o.sbatch_options = {reserved};
    CHECK_THROWS_AS(sprout::slurm_array_script(o), std::invalid_argument);
  }
  for (const char* free : {"-A", "--account=x", "-D", "--arrays", "--output-file", "-p", "-t"}) {
    CAPTURE(free);
    CHECK_FALSE(sprout::is_reserved_sbatch_option(free));
  }
  o.sbatch_options = {"--comment=say \"hi\""};
  CHECK_THROWS_AS(sprout::slurm_array_script(o), std::invalid_argument);
}

TEST_CASE("slurm script: relative paths, no tasks and chunk 0 are refused") {
  auto o = options();
  o.out = "run";
  CHECK_THROWS_AS(sprout::slurm_array_script(o), std::invalid_argument);
  o = options();
  o.tasks = 0;
  CHECK_THROWS_AS(sprout::slurm_merge_script(o), std::invalid_argument);
  o = options();
  o.chunk = 0;
  CHECK_THROWS_AS(sprout::slurm_array_script(o), std::invalid_argument);
}
