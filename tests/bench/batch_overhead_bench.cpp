// What `sprout batch run` costs beyond its plans (docs/batch.md, "Benchmarks"): the same tasks
// planned in one loop of plan_path() in this process, then run by `sprout batch run` as a user
// runs it (one process, --jobs J); the difference per task is the batch's overhead: the process,
// the manifest check, set-up, the result JSON and its file. Then --jobs 2 against --jobs 1.
//   sprout_bench_batch [TASKS [ITERATIONS]]   (default 200 tasks of paper at 50 iterations)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>

#include "sprout/batch/manifest.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/pipeline/plan_setup.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"
#include "sprout/report/plan_report.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The tasks a manifest of `tasks` lines holds: paper, mspgpp, seeds 1.., no refinement.
std::string manifest_text(std::size_t tasks, std::size_t iterations) {
  std::string text;
  for (std::size_t i = 0; i < tasks; ++i) {
    sprout::BatchTask t;
    t.id = std::to_string(i);
    t.id.insert(0, 1, 't');  // not "t" + ...: GCC 12's -Wrestrict misreads it
    t.scenario = "paper";
    t.seeder = "mspgpp";
    t.refine = "none";
    t.seed = i + 1;
    t.iterations = iterations;
    text += sprout::task_to_json(t).dump() + "\n";
  }
  return text;
}

// The plans alone: plan_path() per task in one loop, threads as batch run gives them.
double loop_seconds(const sprout::Manifest& manifest, std::size_t threads) {
  const sprout::SeederRegistry seeders = sprout::builtin_seeder_registry();
  const sprout::RefinerRegistry refiners = sprout::builtin_refiner_registry();
  const auto scenario = std::make_shared<const sprout::Scenario>(sprout::resolve_scenario("paper"));
  const auto start = Clock::now();
  double checksum = 0;
  for (const auto& e : manifest.entries) {
    sprout::PlanSetup setup;
    setup.seeder = e.task->seeder;
    setup.refiner = e.task->refine;
    setup.seed = e.task->seed;
    setup.iterations = e.task->iterations;
    setup.threads = threads;
    const sprout::PlanAssembly plan = sprout::build_plan(setup, seeders, refiners);
    const sprout::Problem problem{std::make_shared<const sprout::Objective>(scenario), plan.spline};
    const auto result = sprout::plan_path(problem, *plan.seeder, plan.refiner.get(), plan.request);
    if (result.found()) checksum += result.candidates.front().evaluation.total;
  }
  const double s = seconds_since(start);
  std::printf("  (checksum of the loop's Z: %.3f)\n", checksum);
  return s;
}

double batch_seconds(const fs::path& manifest, const fs::path& out, std::size_t jobs) {
  fs::remove_all(out);
  const std::string command = std::string("'") + SPROUT_CLI_PATH + "' batch run '" +
                              manifest.string() + "' --quiet --jobs " + std::to_string(jobs) +
                              " --out '" + out.string() + "'";
  const auto start = Clock::now();
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "failed: %s\n", command.c_str());
    std::exit(1);
  }
  return seconds_since(start);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t tasks = argc > 1 ? std::stoul(argv[1]) : 200;
  const std::size_t iterations = argc > 2 ? std::stoul(argv[2]) : 50;
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / ("sprout-bench-batch-" + std::to_string(rd()));
  fs::create_directories(dir);
  const fs::path manifest = dir / "tasks.jsonl";
  std::ofstream(manifest) << manifest_text(tasks, iterations);
  const sprout::Manifest m = sprout::read_manifest(manifest);

  std::printf("%zu tasks of paper, mspgpp at %zu iterations, no refinement; %zu cores\n", tasks,
              iterations, cores);
  const double loop = loop_seconds(m, cores);
  const double one = batch_seconds(manifest, dir / "one", 1);
  const double loop_single = loop_seconds(m, std::max<std::size_t>(1, cores / 2));
  const double two = batch_seconds(manifest, dir / "two", 2);
  std::printf("plan_path loop, %zu thread(s) a plan:  %.3f s (%.2f ms a task)\n", cores, loop,
              1e3 * loop / tasks);
  std::printf("sprout batch run --jobs 1:          %.3f s (%.2f ms a task)\n", one,
              1e3 * one / tasks);
  std::printf("overhead of batch run a task:        %.2f ms\n", 1e3 * (one - loop) / tasks);
  std::printf("plan_path loop, %zu thread(s) a plan:  %.3f s\n",
              std::max<std::size_t>(1, cores / 2), loop_single);
  std::printf("sprout batch run --jobs 2:          %.3f s (%.2f ms a task)\n", two,
              1e3 * two / tasks);
  std::printf("throughput --jobs 2 / --jobs 1:      %.2f\n", one / two);
  fs::remove_all(dir);
  return 0;
}
