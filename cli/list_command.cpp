// `sprout list`: the seeders with their named options (defaults, ranges, one line each), and the
// cost terms of the objective.
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "common_options.hpp"
#include "output.hpp"
#include "plugin_options.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/refine/builtin_refiners.hpp"

namespace sprout::cli {
namespace {

std::string format_value(const OptionSpec& spec, double v) {
  if (spec.kind == OptionKind::boolean) return v != 0 ? "on" : "off";
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string format_range(const OptionSpec& spec) {
  if (spec.kind == OptionKind::boolean) return "on|off";
  std::ostringstream s;  // (a stream: g++ 12 warns falsely on chained string concatenation)
  s << '[' << spec.min << ", " << spec.max << ']';
  return s.str();
}

template <class Registry>
nlohmann::json registry_json(const Registry& registry) {
  nlohmann::json seeders = nlohmann::json::array();
  for (const auto& name : registry.names()) {
    const auto& info = registry.info(name);
    nlohmann::json options = nlohmann::json::array();
    for (const auto& o : info.options) {
      options.push_back({{"name", o.name},
                         {"description", o.description},
                         {"kind", o.kind == OptionKind::boolean   ? "boolean"
                                  : o.kind == OptionKind::integer ? "integer"
                                                                  : "real"},
                         {"default", o.default_value},
                         {"min", o.min},
                         {"max", o.max}});
    }
    seeders.push_back({{"name", name},
                       {"description", info.description},
                       {"capabilities", info.capabilities},
                       {"options", options}});
  }
  return seeders;
}

template <class Registry>
void print_registry(const Registry& registry, const char* heading) {
  std::cout << heading << "\n";
  for (const auto& name : registry.names()) {
    const auto& info = registry.info(name);
    std::cout << "\n  " << name << ": " << info.description << "\n";
    for (const auto& o : info.options) {
      std::cout << "    " << std::left << std::setw(20) << o.name << std::setw(7)
                << format_value(o, o.default_value) << std::setw(16) << format_range(o)
                << o.description << "\n";
    }
  }
  std::cout << "\n";
}

// The cost terms of the scenario's objective (the paper's by default) with the weights in force
// there, and those of the plugins (with "plugin": its name), given or named by the scenario.
nlohmann::json cost_terms_json(const std::string& scenario,
                               const std::vector<std::string>& plugins) {
  const auto objective =
      objective_with_plugins(std::make_shared<const Scenario>(resolve_scenario(scenario)), plugins);
  const PluginSet& loaded = load_plugins({});
  nlohmann::json terms = nlohmann::json::array();
  for (const auto& t : objective->terms()) {
    terms.push_back({{"name", t.term->name()},
                     {"description", t.term->description()},
                     {"weight", t.weight},
                     {"default_weight", t.weight},
                     {"min_weight", 0},
                     {"gradient", t.term->has_gradient() ? "analytic" : "finite differences"}});
    if (const std::size_t n = t.term->defined_waypoints()) terms.back()["defined_waypoints"] = n;
    for (const auto& p : loaded.terms()) {
      if (p.term == t.term) terms.back()["plugin"] = p.plugin;
    }
  }
  return terms;
}

nlohmann::json plugins_json(const std::vector<std::string>& files) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : load_plugins(files).plugins()) {
    out.push_back(
        {{"file", p.file}, {"name", p.name}, {"cost_terms", p.terms}, {"seeders", p.seeders}});
  }
  return out;
}

void print_cost_terms(const nlohmann::json& terms) {
  std::cout << "cost terms (Z = sum of weight * term, eq. 12; the weights in force in the "
               "scenario; change them with scenario weights.<name>, or --weights b1,b2,b3,b4 / "
               "--weight name=value):\n\n";
  int width = 10;  // the names' column, wide enough for a plugin's longer names
  for (const auto& t : terms) {
    width = std::max(width, static_cast<int>(t.at("name").get<std::string>().size()) + 2);
  }
  for (const auto& t : terms) {
    std::cout << "  " << std::left << std::setw(width) << t.at("name").get<std::string>()
              << "weight " << std::setw(4) << t.at("weight").get<double>() << " [0, inf)  "
              << t.at("description").get<std::string>()
              << (t.at("gradient") == "analytic" ? "" : " (gradient by finite differences)")
              << (t.contains("plugin") ? " (plugin " + t.at("plugin").get<std::string>() + ")" : "")
              << "\n";
  }
}

}  // namespace

Command add_list_command(CLI::App& app) {
  auto common = std::make_shared<CommonOptions>();
  auto scenario = std::make_shared<std::string>("paper");
  auto* command = app.add_subcommand(
      "list", "List seeders and refiners with their options, and the cost terms");
  add_common_options(*command, *common,
                     {"Write the list as JSON to this file (-: stdout)",
                      "Print the list as JSON on stdout (also with --out FILE)"});
  command
      ->add_option("--scenario", *scenario,
                   "Show the cost terms' weights in force in this scenario (file or built-in)")
      ->capture_default_str();
  return {command, [common, scenario] {
            const CommonOptions& o = *common;
            if (o.out_is_file()) check_output_paths({{"--out", o.out, ""}});
            const SeederRegistry seeders = all_seeders(o.plugins);
            const RefinerRegistry refiners = builtin_refiner_registry();
            if (o.json || !o.out.empty()) {
              const nlohmann::json list = {{"seeders", registry_json(seeders)},
                                           {"refiners", registry_json(refiners)},
                                           {"cost_terms", cost_terms_json(*scenario, o.plugins)},
                                           {"plugins", plugins_json(o.plugins)}};
              if (o.out_is_file()) {
                write_file_atomically(o.out, list.dump(2) + "\n");
                summary_stream(o) << "list: wrote " << list["seeders"].size() << " seeders, "
                                  << list["refiners"].size() << " refiners and "
                                  << list["cost_terms"].size() << " cost terms to " << o.out
                                  << "\n";
              }
              if (o.json || o.out == "-") emit_json(list, "");
            } else {
              print_registry(seeders, "seeders (sprout plan --seeder NAME --set option=value):");
              print_registry(refiners,
                             "refiners (sprout plan --refine NAME --set refine.option=value; "
                             "none to skip):");
              print_cost_terms(cost_terms_json(*scenario, o.plugins));
            }
            return 0;
          }};
}

}  // namespace sprout::cli
