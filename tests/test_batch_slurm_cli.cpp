// `sprout batch slurm` from the command line: the scripts it writes, bad input (exit 2, one line
// naming the option, nothing written), and --submit against a stand-in sbatch (the real one, on
// a real cluster, is tests/slurm/test_slurm_batch.sh's).
#include <doctest/doctest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using sprout::test::check_bad_input;
using sprout::test::check_clean;
using sprout::test::contains;
using sprout::test::quoted;
using sprout::test::read_text;
using sprout::test::run_sprout;
using sprout::test::TempDir;

std::string task(const std::string& id, const std::string& seeder = "mspgpp") {
  return R"({"id":")" + id + R"(","scenario":"paper","seeder":")" + seeder +
         R"(","seed":1,"iterations":5,"refine":"none"})" + "\n";
}

// Five tasks, with a blank line and a comment, which are not tasks.
fs::path five_tasks(const TempDir& dir) {
  return dir.write("tasks.jsonl",
                   task("a") + task("b") + "\n# not a task\n" + task("c") + task("d") + task("e"));
}

// A stand-in sbatch in DIR/bin: logs its arguments to DIR/sbatch.log, prints the job ids 41 and
// "42;cluster" (as --parsable does), or fails like sbatch when `fail` is set.
std::string fake_sbatch(const TempDir& dir, bool fail) {
  fs::create_directories(dir.file("bin"));
  const std::string log = dir.file("sbatch.log").string();
  const std::string script =
      fail ? "#!/bin/sh\necho 'sbatch: error: Batch job submission failed: Invalid account' >&2\n"
             "exit 1\n"
           : "#!/bin/sh\necho \"$*\" >>" + quoted(log) + "\nif grep -q dependency " + quoted(log) +
                 "; then echo '42;cluster'; else echo 41; fi\n";
  const auto path = dir.write("bin/sbatch", script);
  chmod(path.c_str(), 0755);
  return "PATH=" + quoted(dir.file("bin").string()) + ":\"$PATH\"";
}

}  // namespace

TEST_CASE("batch slurm: writes the array and the merge script, with absolute paths") {
  TempDir dir;
  const auto manifest = five_tasks(dir);
  const auto out = dir.file("run");
  const auto r = run_sprout(dir, "batch slurm " + quoted(manifest.string()) + " --out " +
                                     quoted(out.string()) + " --chunk 2 --max-running 2 -- " +
                                     "--time=10 '--comment=two words'");
  check_clean(r);
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  CHECK(contains(r.out, "5 tasks in 3 array elements"));
  CHECK(contains(r.out, "sbatch --dependency=afterok:"));
  const std::string array = read_text(out / "slurm" / "array.sbatch");
  CHECK(contains(array, "\n#SBATCH --array=0-2%2\n"));
  CHECK(contains(array, "#SBATCH --output=" + (out / "slurm/logs/array-%A_%a.out").string()));
  CHECK(contains(array, "#SBATCH --time=10 \"--comment=two words\"\n"));
  CHECK(contains(array, " batch run " + manifest.string() + " --out " + out.string() + " "));
  CHECK(contains(array, "exec " + fs::canonical(SPROUT_CLI_PATH).string() + " batch run"));
  const std::string merge = read_text(out / "slurm" / "merge.sbatch");
  CHECK(contains(merge, " batch merge " + out.string() + " --out " + (out / "table.csv").string()));
  CHECK(fs::is_directory(out / "slurm" / "logs"));
  CHECK((fs::status(out / "slurm" / "array.sbatch").permissions() & fs::perms::owner_exec) !=
        fs::perms::none);
  // The jobs run the program named by --sprout, as given but absolute.
  const auto again =
      run_sprout(dir, "batch slurm " + quoted(manifest.string()) + " --out " +
                          quoted(out.string()) + " --sprout " + quoted(SPROUT_CLI_PATH));
  REQUIRE(again.code == 0);
  CHECK(contains(read_text(out / "slurm" / "array.sbatch"), "\n#SBATCH --array=0-4\n"));
}

TEST_CASE("batch slurm: bad input names the option, exits 2 and writes nothing") {
  TempDir dir;
  const std::string manifest = quoted(five_tasks(dir).string());
  const std::string out = " --out " + quoted(dir.file("run").string());
  check_bad_input(run_sprout(dir, "batch slurm " + manifest + out + " --chunk 0"), {"--chunk"});
  check_bad_input(run_sprout(dir, "batch slurm " + manifest + out + " --chunk -3"), {"--chunk"});
  check_bad_input(run_sprout(dir, "batch slurm " + quoted(dir.file("none.jsonl").string()) + out),
                  {"none.jsonl"});
  dir.write("empty.jsonl", "\n# nothing\n");
  check_bad_input(run_sprout(dir, "batch slurm " + quoted(dir.file("empty.jsonl").string()) + out),
                  {"empty.jsonl", "no task"});
  dir.write("bad.jsonl", task("a") + "{\"id\": \n");
  check_bad_input(run_sprout(dir, "batch slurm " + quoted(dir.file("bad.jsonl").string()) + out),
                  {"bad.jsonl", "line 2"});
  dir.write("seeder.jsonl", task("a") + task("b", "no-such-seeder"));
  check_bad_input(run_sprout(dir, "batch slurm " + quoted(dir.file("seeder.jsonl").string()) + out),
                  {"seeder.jsonl", "line 2", "seeder"});
  check_bad_input(run_sprout(dir, "batch slurm " + manifest + out + " -- --array=0-3"),
                  {"--array=0-3"});
  check_bad_input(run_sprout(dir, "batch slurm " + manifest + out + " -- -o x.log"), {"-o"});
  check_bad_input(run_sprout(dir, "batch slurm " + manifest + out + " stray"), {"stray", "--"});
  check_bad_input(run_sprout(dir, "batch slurm " + manifest + out + " --sprout " +
                                      quoted(dir.file("no-sprout").string())),
                  {"--sprout"});
  CHECK_FALSE(fs::exists(dir.file("run")));
}

TEST_CASE("batch slurm --submit: the array, then the merge job after it; both ids printed") {
  TempDir dir;
  const std::string path = fake_sbatch(dir, false);
  const auto out = dir.file("run");
  const auto r = run_sprout(dir,
                            "batch slurm " + quoted(five_tasks(dir).string()) + " --out " +
                                quoted(out.string()) + " --chunk 3 --submit",
                            path);
  check_clean(r);
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  CHECK(contains(r.out, "\narray job 41\n"));
  CHECK(contains(r.out, "\nmerge job 42\n"));
  const auto calls = sprout::test::lines_of(read_text(dir.file("sbatch.log")));
  REQUIRE(calls.size() == 2);
  CHECK(calls[0] == "--parsable " + (out / "slurm" / "array.sbatch").string());
  CHECK(calls[1] ==
        "--parsable --dependency=afterok:41 " + (out / "slurm" / "merge.sbatch").string());
}

TEST_CASE("batch slurm --submit: a failing sbatch is one error line and exit 1") {
  TempDir dir;
  const std::string path = fake_sbatch(dir, true);
  const auto r = run_sprout(dir,
                            "batch slurm " + quoted(five_tasks(dir).string()) + " --out " +
                                quoted(dir.file("run").string()) + " --submit",
                            path);
  check_clean(r);
  CAPTURE(r.err);
  CHECK(r.code == 1);
  const auto lines = sprout::test::lines_of(r.err);
  REQUIRE(lines.size() == 1);
  CHECK(contains(lines[0], "sprout: error: sbatch did not submit"));
  CHECK(contains(lines[0], "Invalid account"));
  CHECK_FALSE(contains(r.out, "array job"));
  // The scripts are written: submitting them by hand is the way on.
  CHECK(fs::exists(dir.file("run") / "slurm" / "array.sbatch"));

  const auto none = run_sprout(dir,
                               "batch slurm " + quoted(five_tasks(dir).string()) + " --out " +
                                   quoted(dir.file("run").string()) + " --submit",
                               "PATH=" + quoted(dir.file("nowhere").string()));
  CHECK(none.code == 1);
  CHECK(contains(none.err, "cannot run 'sbatch'"));
}
