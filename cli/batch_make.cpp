// `sprout batch make --scenarios A,B --seeders S,T --seeds 1-100 --refine none,nlopt`: the
// manifest of the cartesian product, one task line each, scenario-major, then seeder, refiner
// and seed, in the order given: the same options always give the same file.
#include <iostream>
#include <set>
#include <sstream>

#include "batch_commands.hpp"
#include "finite_number.hpp"
#include "output.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/batch/manifest.hpp"

namespace sprout::cli {
namespace {

struct MakeOptions {
  std::string scenarios = "paper", seeders = "mspgpp", seeds = "1", refine = "none";
  std::size_t iterations = 200, evaluations = 0, threads = 0;
  double time_limit = 0;
  std::vector<std::string> settings, weights;
  std::string out;
};

std::vector<std::string> list_items(const std::string& text, const std::string& option) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (item.empty()) throw InputError(option, "has an empty item in '" + text + "'");
    items.push_back(item);
  }
  if (items.empty()) throw InputError(option, "names nothing");
  return items;
}

std::uint64_t seed_number(const std::string& text) {
  if (text.empty() || text.size() > 19 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    throw InputError("--seeds", "expects seeds like 1-100 or 1,5,9, got '" + text + "'");
  }
  return std::stoull(text);
}

// "1-100", "7", "1-3,10,20-22": in that order, each seed once.
std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  for (const auto& part : list_items(text, "--seeds")) {
    const auto dash = part.find('-');
    const std::uint64_t first = seed_number(part.substr(0, dash));
    const std::uint64_t last =
        dash == std::string::npos ? first : seed_number(part.substr(dash + 1));
    if (last < first) throw InputError("--seeds", "range '" + part + "' runs backwards");
    if (last - first >= 10000000) throw InputError("--seeds", "range '" + part + "' is too long");
    for (std::uint64_t s = first;; ++s) {
      if (seen.insert(s).second) seeds.push_back(s);
      if (s == last) break;
    }
  }
  return seeds;
}

// An id part from a name: a scenario file's stem, with anything outside [A-Za-z0-9._-] as '-'.
std::string id_part(const std::string& name, bool is_scenario) {
  std::string base = name;
  if (is_scenario) {
    const auto slash = base.find_last_of('/');
    if (slash != std::string::npos) base = base.substr(slash + 1);
    const auto dot = base.rfind('.');
    if (dot != std::string::npos && dot > 0) base = base.substr(0, dot);
  }
  std::string out;
  for (char c : base) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
    out += ok ? c : '-';
  }
  return out.empty() ? "x" : out;
}

int run(const MakeOptions& o) {
  const auto scenarios = list_items(o.scenarios, "--scenarios");
  const auto seeders = list_items(o.seeders, "--seeders");
  const auto refiners = list_items(o.refine, "--refine");
  const auto seeds = parse_seeds(o.seeds);
  std::vector<std::pair<std::string, double>> weights;
  for (const auto& w : o.weights) {
    const auto eq = w.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("--weight", "expects name=value, got '" + w + "'");
    }
    weights.emplace_back(w.substr(0, eq), parse_finite_number(w.substr(eq + 1), "--weight"));
  }
  std::string text;
  std::set<std::string> ids;
  for (const auto& scenario : scenarios) {
    for (const auto& seeder : seeders) {
      for (const auto& refine : refiners) {
        for (const auto seed : seeds) {
          BatchTask t;
          t.id = id_part(scenario, true) + "_" + id_part(seeder, false) + "_" +
                 id_part(refine, false) + "_s" + std::to_string(seed);
          if (!ids.insert(t.id).second) {
            throw InputError("--scenarios", "two tasks would have the id '" + t.id +
                                                "': give the scenario files distinct names");
          }
          t.scenario = scenario;
          t.seeder = seeder;
          t.refine = refine;
          t.seed = seed;
          t.iterations = o.iterations;
          t.evaluations = o.evaluations;
          t.threads = o.threads;
          t.time_limit = o.time_limit;
          t.weights = weights;
          t.settings = o.settings;
          text += task_to_json(t).dump() + "\n";
        }
      }
    }
  }
  if (o.out.empty() || o.out == "-") {
    std::cout << text;
  } else {
    check_output_paths({{"--out", o.out, ""}});
    write_file_atomically(o.out, text);
  }
  return 0;
}

}  // namespace

Command add_batch_make_command(CLI::App& batch) {
  auto o = std::make_shared<MakeOptions>();
  auto* c = batch.add_subcommand(
      "make", "Write a manifest: every scenario x seeder x refiner x seed, one task a line");
  c->add_option("--scenarios", o->scenarios, "Comma-separated scenario files or built-in names")
      ->capture_default_str();
  c->add_option("--seeders", o->seeders, "Comma-separated seeders")->capture_default_str();
  c->add_option("--seeds", o->seeds, "Seeds: 1-100, 1,5,9 or 1-3,10")->capture_default_str();
  c->add_option("--refine", o->refine, "Comma-separated refiners (none, nlopt, nlopt:LD_MMA, ...)")
      ->capture_default_str();
  c->add_option("--iterations", o->iterations, "Iterations of every task")->capture_default_str();
  c->add_option("--evaluations", o->evaluations, "Evaluation budget of every task (0: none)")
      ->capture_default_str();
  c->add_option("--time-limit", o->time_limit, "Seconds per plan (0: none)")->capture_default_str();
  c->add_option("--threads", o->threads,
                "Threads of every plan (0: cores / --jobs of the run; the result is the same)")
      ->capture_default_str();
  c->add_option("--set", o->settings,
                "name=value or refine.name=value for every task (repeatable)");
  c->add_option("--weight", o->weights, "term=weight for every task (repeatable)");
  c->add_option("--out", o->out, "Write the manifest to this file (default, or -: stdout)");
  return {c, [o] { return run(*o); }};
}

}  // namespace sprout::cli
