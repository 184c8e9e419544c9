// The scaling measurements of docs/benchmarks.md (issue 16): random spheres over the paper's
// terrain stretched to 1, 5 and 20 km, at 10 to 10 000 threats. Per row: one exact evaluation of
// the straight start-target line (100 waypoints) with the threat index and without it (the plain
// loop over every threat), and `sprout plan` with its defaults run as a user runs it: wall time,
// feasible or not, and the peak resident size of that process. Prints a Markdown table.
// Usage: sprout_bench_scaling [--threats N,...] [--km K,...] [--time-limit S] [--seed N]
//        sprout_bench_scaling --threshold: the evaluation with the tree forced against the plain
//        loop at a few small counts, 1 km map (where ThreatIndex::kMinIndexed comes from)
//        sprout_bench_scaling --scenes DIR [--threats ...] [--km ...]: writes each row's scene to
//        DIR/scaling_<km>km_<threats>.json and measures nothing (for a profiler's runs)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "sprout/base/rng.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/scenario/threat_index.hpp"

namespace {

using namespace sprout;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

struct Settings {
  std::vector<std::size_t> threats{10, 100, 1000, 10000};
  std::vector<double> km{1, 5, 20};
  double time_limit = 120;  // s per plan; a plan stopped by it is marked
  std::uint64_t seed = 1;
  bool threshold = false;
  std::string scenes;  // --scenes DIR: write the scenes there and measure nothing
};

std::vector<double> numbers(const char* list) {
  std::vector<double> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::stod(item));
  return out;
}

// The paper scenario stretched horizontally to `km` km across (x; y keeps its proportion), on a
// 5 m grid at 1 km and a 10 m grid beyond, with `count` random spheres of radius 10-30 m at 150-350
// m. A sphere that would hold the start or the target (within its danger radius and 50 m) is drawn
// again, so that every scene is valid; whether a path exists is left to the planner.
nlohmann::json scene(double km, std::size_t count, std::uint64_t seed) {
  nlohmann::json doc = builtin_scenario_document("paper");
  const double f = km * 1000 / 1045;
  const double x = 1045 * f, y = 879 * f;
  doc["name"] = "scaling";
  doc["bounds"]["x"] = {0, x};
  doc["bounds"]["y"] = {0, y};
  doc["start"] = {100 * f, 100 * f, 300};
  doc["target"] = {850 * f, 750 * f, 250};
  doc["terrain"]["cell_size"] = km <= 1 ? 5 : 10;
  const Vec3 start(100 * f, 100 * f, 300), target(850 * f, 750 * f, 250);
  Rng rng(seed * 1'000'003 + count);
  nlohmann::json threats = nlohmann::json::array();
  while (threats.size() < count) {
    const Vec3 c(rng.uniform(0, x), rng.uniform(0, y), rng.uniform(150, 350));
    const double r = rng.uniform(10, 30);
    // L of eq. 19 at the paper's UAV is below 3 (R_o + v) = 3 R_o + 60.
    const double keep_out = 3 * r + 60 + 50;
    if ((c - start).norm() < keep_out || (c - target).norm() < keep_out) continue;
    threats.push_back({{"center", {c.x(), c.y(), c.z()}}, {"radius", r}});
  }
  doc["threats"] = threats;
  return doc;
}

Waypoints straight_line(const Scenario& s, std::size_t n) {
  Waypoints path;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n - 1);
    path.push_back(s.start + t * (s.target - s.start));
  }
  return path;
}

// Microseconds per exact evaluation: the median of 7 rounds of enough calls for 50 ms.
double evaluation_us(const Objective& objective, const Waypoints& path) {
  const auto once = [&] {
    const auto t0 = Clock::now();
    const Evaluation e = objective.evaluate(path);
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    return e.total == -1 ? 0 : us;  // keeps the evaluation from being optimised away
  };
  const double first = once();
  const std::size_t calls = std::clamp<std::size_t>(static_cast<std::size_t>(5e4 / first), 1, 1000);
  std::vector<double> rounds;
  for (int r = 0; r < 7; ++r) {
    double sum = 0;
    for (std::size_t c = 0; c < calls; ++c) sum += once();
    rounds.push_back(sum / static_cast<double>(calls));
  }
  std::sort(rounds.begin(), rounds.end());
  return rounds[rounds.size() / 2];
}

struct PlanRun {
  double seconds = 0;
  int exit_code = -1;
  long peak_kb = 0;
  bool feasible = false;
  bool interrupted = false;
};

// `sprout plan <file> --quiet --seed N --out <json>` in a process of its own: wall time, exit code
// and peak resident size (wait4's ru_maxrss, that process alone).
PlanRun run_plan(const fs::path& file, const fs::path& out, const Settings& run) {
  const std::string limit = std::to_string(run.time_limit), seed = std::to_string(run.seed);
  std::vector<std::string> args{SPROUT_CLI_PATH, "plan", file.string(), "--quiet",
                                "--seed",        seed,   "--out",       out.string(),
                                "--time-limit",  limit};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  PlanRun r;
  const auto t0 = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.peak_kb = usage.ru_maxrss;
  std::ifstream in(out);
  if (in) {
    const nlohmann::json result = nlohmann::json::parse(in, nullptr, false);
    if (result.is_object()) {
      r.feasible = result.value("feasible", false);
      r.interrupted = result.value("interrupted", false);
    }
  }
  return r;
}

// The tree forced on (min_indexed 0) against the plain loop, at the counts around the threshold.
void measure_threshold(const Settings& run) {
  std::printf("| threats | plain loop, µs | tree, µs | tree / plain |\n|---|---|---|---|\n");
  for (const std::size_t count : {2, 4, 8, 12, 16, 24, 32, 64}) {
    const nlohmann::json doc = scene(1, count, run.seed);
    auto plain = std::make_shared<Scenario>(parse_scenario(doc, "."));
    plain->threat_index.reset();
    auto tree = std::make_shared<Scenario>(*plain);
    tree->threat_index = std::make_shared<const ThreatIndex>(tree->zones, 0);
    const Waypoints line = straight_line(*plain, 100);
    const double a = evaluation_us(Objective(plain), line),
                 b = evaluation_us(Objective(tree), line);
    std::printf("| %zu | %.1f | %.1f | %.2f |\n", count, a, b, b / a);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Settings run;
  for (int i = 1; i < argc; i += 2) {
    if (!std::strcmp(argv[i], "--threshold")) {
      run.threshold = true;
      --i;
    } else if (i + 1 >= argc) {
      std::fprintf(stderr, "%s needs a value\n", argv[i]);
      return 2;
    } else if (!std::strcmp(argv[i], "--threats")) {
      run.threats.clear();
      for (double v : numbers(argv[i + 1])) run.threats.push_back(static_cast<std::size_t>(v));
    } else if (!std::strcmp(argv[i], "--km")) {
      run.km = numbers(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--time-limit")) {
      run.time_limit = std::stod(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--seed")) {
      run.seed = std::stoull(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--scenes")) {
      run.scenes = argv[i + 1];
    } else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (run.threshold) {
    measure_threshold(run);
    return 0;
  }
  if (!run.scenes.empty()) {
    fs::create_directories(run.scenes);
    for (const double km : run.km) {
      for (const std::size_t count : run.threats) {
        char name[64];
        std::snprintf(name, sizeof name, "scaling_%gkm_%zu.json", km, count);
        std::ofstream(fs::path(run.scenes) / name) << scene(km, count, run.seed).dump();
      }
    }
    return 0;
  }
  const fs::path dir =
      fs::temp_directory_path() / ("sprout_bench_scaling_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::printf(
      "| map | threats | exact evaluation, µs | without the index, µs | speedup | plan wall, s "
      "| plan feasible | plan exit | peak RSS, MB |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  for (const double km : run.km) {
    for (const std::size_t count : run.threats) {
      const nlohmann::json doc = scene(km, count, run.seed);
      const fs::path file = dir / "scene.json", out = dir / "plan.json";
      std::ofstream(file) << doc.dump();
      fs::remove(out);
      auto indexed = std::make_shared<Scenario>(parse_scenario(doc, dir));
      auto plain = std::make_shared<Scenario>(*indexed);
      plain->threat_index.reset();
      const Waypoints line = straight_line(*indexed, 100);
      const double with_index = evaluation_us(Objective(indexed), line);
      const double without = evaluation_us(Objective(plain), line);
      const PlanRun plan = run_plan(file, out, run);
      std::printf("| %g km | %zu | %.0f | %.0f | %.1fx | %.2f%s | %s | %d | %.0f |\n", km, count,
                  with_index, without, without / with_index, plan.seconds,
                  plan.interrupted ? " (time limit)" : "", plan.feasible ? "yes" : "no",
                  plan.exit_code, static_cast<double>(plan.peak_kb) / 1024.0);
      std::fflush(stdout);
    }
  }
  fs::remove_all(dir);
  return 0;
}
