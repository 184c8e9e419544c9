// What `sprout batch run` costs beyond its plans (docs/batch.md, "Benchmarks"): the same tasks
// planned in one loop of plan_path() in this process, then run by `sprout batch run` as a user
// runs it (one process, --jobs J); the difference per task is the batch's overhead: the process,
// the manifest check, set-up, the result JSON and its file. Then --jobs 2 against --jobs 1.
//   sprout_bench_batch [TASKS [ITERATIONS [ROUNDS]]]   (default: 200 tasks of paper at 50
//   iterations, 3 rounds of the throughput comparison)
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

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

// CPU seconds (user + system) of this process, or of its waited-for children: unlike wall
// time, not inflated when other work shares the cores.
double cpu_seconds(int who) {
  rusage u{};
  getrusage(who, &u);
  const auto s = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return s(u.ru_utime) + s(u.ru_stime);
}

struct Timing {
  double wall = 0, cpu = 0;
};

// The tasks a manifest of `tasks` lines holds: paper, mspgpp, seeds 1.., no refinement.
std::string manifest_text(std::size_t tasks, std::size_t iterations, std::size_t threads) {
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
    t.threads = threads;  // 0: as batch run decides
    text += sprout::task_to_json(t).dump() + "\n";
  }
  return text;
}

// The plans alone: plan_path() per task in one loop, threads as batch run gives them.
Timing loop_seconds(const sprout::Manifest& manifest, std::size_t threads) {
  const sprout::SeederRegistry seeders = sprout::builtin_seeder_registry();
  const sprout::RefinerRegistry refiners = sprout::builtin_refiner_registry();
  const auto scenario = std::make_shared<const sprout::Scenario>(sprout::resolve_scenario("paper"));
  const auto start = Clock::now();
  const double cpu = cpu_seconds(RUSAGE_SELF);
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
  const Timing t{seconds_since(start), cpu_seconds(RUSAGE_SELF) - cpu};
  std::printf("  (checksum of the loop's Z: %.3f)\n", checksum);
  return t;
}

Timing batch_seconds(const fs::path& manifest, const fs::path& out, std::size_t jobs) {
  fs::remove_all(out);
  const std::string command = std::string("'") + SPROUT_CLI_PATH + "' batch run '" +
                              manifest.string() + "' --quiet --jobs " + std::to_string(jobs) +
                              " --out '" + out.string() + "'";
  const auto start = Clock::now();
  const double cpu = cpu_seconds(RUSAGE_CHILDREN);
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "failed: %s\n", command.c_str());
    std::exit(1);
  }
  return {seconds_since(start), cpu_seconds(RUSAGE_CHILDREN) - cpu};
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t tasks = argc > 1 ? std::stoul(argv[1]) : 200;
  const std::size_t iterations = argc > 2 ? std::stoul(argv[2]) : 50;
  const std::size_t rounds = std::max<std::size_t>(1, argc > 3 ? std::stoul(argv[3]) : 3);
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / ("sprout-bench-batch-" + std::to_string(rd()));
  fs::create_directories(dir);
  std::printf("%zu tasks of paper, mspgpp at %zu iterations, no refinement; %zu cores\n", tasks,
              iterations, cores);

  // The overhead: one thread a plan in both, so that only the batch's own work differs.
  const fs::path single = dir / "single.jsonl";
  std::ofstream(single) << manifest_text(tasks, iterations, 1);
  const Timing loop = loop_seconds(sprout::read_manifest(single), 1);
  const Timing one_single = batch_seconds(single, dir / "single", 1);
  std::printf("plan_path loop, 1 thread:       %7.3f s wall, %7.3f s CPU\n", loop.wall, loop.cpu);
  std::printf("batch run --jobs 1, 1 thread:   %7.3f s wall, %7.3f s CPU\n", one_single.wall,
              one_single.cpu);
  std::printf("overhead a task:                %7.2f ms wall, %7.2f ms CPU\n",
              1e3 * (one_single.wall - loop.wall) / static_cast<double>(tasks),
              1e3 * (one_single.cpu - loop.cpu) / static_cast<double>(tasks));

  // Throughput: the batch's scaling over the cores, so the same one-thread plans in both; rounds
  // alternate --jobs 1 and --jobs 2, so that a change in the machine's speed (another tenant on the
  // host) falls on both, and the median of the rounds' ratios is the figure.
  std::vector<double> ratios;
  for (std::size_t round = 1; round <= rounds; ++round) {
    const Timing one = batch_seconds(single, dir / "one", 1);
    const Timing two = batch_seconds(single, dir / "two", 2);
    ratios.push_back(one.wall / two.wall);
    std::printf(
        "round %zu: --jobs 1 %7.3f s wall, %7.3f s CPU; --jobs 2 %7.3f s wall, %7.3f s CPU; "
        "ratio %.2f\n",
        round, one.wall, one.cpu, two.wall, two.cpu, ratios.back());
  }
  std::sort(ratios.begin(), ratios.end());
  std::printf("throughput --jobs 2 / --jobs 1, one thread a plan: median %.2f of %zu round(s)\n",
              ratios[ratios.size() / 2], ratios.size());

  // What a user gets without fixing threads: --jobs 1 gives its plan every core.
  const fs::path manifest = dir / "tasks.jsonl";
  std::ofstream(manifest) << manifest_text(tasks, iterations, 0);
  const Timing shared = batch_seconds(manifest, dir / "shared", 1);
  std::printf("batch run --jobs 1, %zu threads a plan: %7.3f s wall, %7.3f s CPU\n", cores,
              shared.wall, shared.cpu);
  fs::remove_all(dir);
  return 0;
}
