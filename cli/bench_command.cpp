// `sprout bench [SCENARIO...] --seeders a,b,c --runs R --iterations N --out DIR`: every seeder on
// every scenario for R seeds under one budget; the Table 5 layout on stdout, everything in DIR.
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "commands.hpp"
#include "common_options.hpp"
#include "endpoint_options.hpp"
#include "library_words.hpp"
#include "output.hpp"
#include "plugin_options.hpp"
#include "run_watch.hpp"
#include "scene_output.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/bench/bench_report.hpp"
#include "sprout/bench/bench_scene.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/pipeline/plan_setup.hpp"
#include "sprout/plugins/offered_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"

namespace sprout::cli {
namespace {

struct BenchOptions {
  std::vector<std::string> scenarios;
  std::string seeders;
  std::size_t runs = 10;
  std::size_t iterations = 50;
  std::size_t evaluations = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> settings;
  std::string html;
  std::string refine = "none";
  std::size_t threads = 0;
  EndpointOptions endpoints;  // --start, --target: of every scenario
  CommonOptions common;       // --out DIR: a folder
};

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

// A scenario name as a file-name part: letters, digits, '-' and '_' only.
std::string file_part(const std::string& name) {
  std::string out;
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '_';
  return out.empty() ? "scenario" : out;
}

// --set seeder.option=value applies to that seeder only.
void apply_settings(const std::vector<std::string>& settings,
                    const std::vector<std::string>& seeders, std::vector<OptionValues>& options) {
  for (const auto& s : settings) {
    const auto dot = s.find('.');
    if (dot == std::string::npos || dot == 0) {
      throw InputError("--set", "expected seeder.option=value, got '" + s + "'");
    }
    const std::string seeder = s.substr(0, dot);
    bool applied = false;
    for (std::size_t k = 0; k < seeders.size(); ++k) {
      if (seeders[k] != seeder) continue;
      options[k].assign(s.substr(dot + 1));
      applied = true;
    }
    if (!applied) throw InputError("--set", "'" + seeder + "' is not among --seeders");
  }
}

int run(const BenchOptions& o) {
  const std::string& out = o.common.out;
  const std::vector<std::string>& plugins = o.common.plugins;
  if (out == "-") {
    throw InputError("--out", "names bench's folder of files; for the JSON on stdout use --json");
  }
  if (o.runs < 1 || o.runs > 10000) throw InputError("--runs", "must be between 1 and 10000");
  in_cli_words([&] {
    validate_iterations(o.iterations);
    validate_threads(o.threads);
  });
  BenchConfig config;
  config.objective = [&plugins](std::shared_ptr<const Scenario> s) {
    return objective_with_plugins(std::move(s), plugins);
  };
  // By default sprout's own seeders and the plugins'; pagmo's are named (pagmo:cmaes, ...).
  config.seeders =
      o.seeders.empty() ? default_bench_seeders(load_plugins(plugins)) : split_list(o.seeders);
  if (config.seeders.empty()) throw InputError("--seeders", "names no seeder");
  const SeederRegistry registry = seeder_registry(plugins, config.seeders);
  std::vector<OptionValues> options;
  for (const auto& name : config.seeders) options.push_back(registry.default_options(name));
  apply_settings(o.settings, config.seeders, options);
  std::set<std::string> names;
  for (const auto& s : o.scenarios.empty() ? std::vector<std::string>{"paper"} : o.scenarios) {
    config.scenarios.push_back(
        std::make_shared<const Scenario>(scenario_with_endpoints(s, o.endpoints)));
    if (!names.insert(config.scenarios.back()->name).second) {
      throw InputError("scenario", "two scenarios are named '" + config.scenarios.back()->name +
                                       "'; give each its own \"name\"");
    }
  }
  if (o.refine != "none") {
    const RefinerRegistry refiners = builtin_refiner_registry();
    config.refiner_name = resolve_refiner_alias(o.refine);
    config.refiner =
        refiners.create(config.refiner_name, refiners.default_options(config.refiner_name));
  }
  config.threads = o.threads;
  config.runs = o.runs;
  config.budget = Budget{o.iterations, o.evaluations, 0};
  config.first_seed = o.seed;
  // The page shows one scenario's terrain and threats: a bench of several would need one each.
  if (!o.html.empty() && config.scenarios.size() != 1) {
    throw InputError(
        "--html", "shows one scenario; this bench has " + std::to_string(config.scenarios.size()));
  }
  if (o.html == "-") {
    throw InputError("--html",
                     "'-' is stdout, which already holds bench's table (or, with "
                     "--json, bench.json); give the page a file");
  }
  if (!o.html.empty()) check_output_paths({{"--html", o.html, ""}});
  if (!out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) throw InputError("--out", "cannot create folder '" + out + "': " + ec.message());
  }

  RunWatch watch(o.common);
  config.control = &watch.control();
  BenchResult result;
  watch.run([&] { result = run_bench(config, registry, options, nullptr); });

  const std::string table = bench_markdown(result);
  if (!o.html.empty()) {
    const auto& scenario = config.scenarios.front();
    write_files_atomically(
        {scene_output(o.html, *config.objective(scenario), bench_scene(result, *scenario))});
  }
  // stdout: the table, or with --json the bench.json that --out writes.
  const std::string json_text = bench_json(result).dump(1) + "\n";
  std::cout << (o.common.json ? json_text : table);
  if (!out.empty()) {
    const std::filesystem::path dir(out);
    write_file_atomically((dir / "summary.md").string(), table);
    write_file_atomically((dir / "runs.csv").string(), bench_csv(result));
    write_file_atomically((dir / "bench.json").string(), json_text);
    for (const auto& s : config.scenarios) {
      const std::string part = file_part(s->name);
      write_file_atomically((dir / ("convergence-" + part + ".svg")).string(),
                            bench_convergence_svg(result, s->name));
      write_file_atomically((dir / ("paths-" + part + ".svg")).string(),
                            bench_top_view_svg(result, *s));
    }
    summary_stream(o.common) << "bench: wrote summary.md, runs.csv, bench.json and figures to "
                             << out << "\n";
  }
  return watch.exit_code(0);
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  auto* command = app.add_subcommand(
      "bench", "Compare seeders over many seeds: the paper's Table 5, CSV, JSON and figures");
  command->add_option("scenarios", o->scenarios,
                      "Scenario files or built-in names (default paper)");
  add_endpoint_options(*command, o->endpoints);
  command->add_option(
      "--seeders", o->seeders,
      "Comma-separated seeders (default: sprout's own, mspgpp,pgpp,pso,gwo,rrt, then "
      "every --plugin's; pagmo:* only by name)");
  command->add_option("--runs", o->runs, "Seeds per seeder and scenario")->capture_default_str();
  command->add_option("--iterations", o->iterations, "Iteration budget of every run (paper: 50)")
      ->capture_default_str();
  command->add_option("--evaluations", o->evaluations, "Evaluation budget too (0: none)")
      ->capture_default_str();
  command->add_option("--seed", o->seed, "Seed of the first run; run r uses seed + r")
      ->capture_default_str();
  command->add_option("--set", o->settings, "seeder.option=value for one seeder (repeatable)");
  command
      ->add_option("--refine", o->refine,
                   "Also refine every run with this refiner (nlopt, ipopt, ...; default none)")
      ->capture_default_str();
  command
      ->add_option("--threads", o->threads,
                   "Threads of each run's seeding and, with --refine, candidates refined at once "
                   "(0: one per core); the result is the same")
      ->capture_default_str();
  command->add_option("--html", o->html,
                      "Write a 3-D view of each seeder's best path: one self-contained web page");
  add_common_options(*command, o->common,
                     {"Folder for summary.md, runs.csv, bench.json, SVG figures",
                      "Print bench.json on stdout instead of the table"});
  return {command, [o] { return run(*o); }};
}

}  // namespace sprout::cli
