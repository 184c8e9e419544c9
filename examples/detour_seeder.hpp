#pragma once
// A seeder of the user's own: random detours. Each iteration bends the straight start-target
// line sideways by a random amount and lifts it to a random cruise altitude, as the control
// points of the problem's B-spline, and offers it. Crude, but it shows everything a seeder needs:
// SeedRecorder keeps the budget, scores exactly, pools the best distinct candidates and records
// the history; sprout::Rng makes it repeatable from the request's seed. Used by custom_seeder.cpp
// and by the plugin (example_plugin.cpp).
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "sprout/base/rng.hpp"
#include "sprout/pipeline/option_table.hpp"
#include "sprout/pipeline/seed_recorder.hpp"
#include "sprout/pipeline/seeder_registry.hpp"

// What the seeder's options set, with their defaults.
struct DetourParams {
  double max_offset = 400;  // largest sideways bend, m
  double jitter = 0.2;      // relative noise on each control point's bend
};

class DetourSeeder final : public sprout::Seeder {
 public:
  explicit DetourSeeder(DetourParams params = {}) : p_(params) {}

  sprout::SeedResult seed(const sprout::Problem& problem,
                          const sprout::SeedRequest& request) const override {
    const sprout::Scenario& s = problem.scenario();
    const std::size_t m = problem.spline.control_points;
    const sprout::Vec3 along = s.target - s.start;
    const sprout::Vec3 side = sprout::Vec3(-along.y(), along.x(), 0).normalized();
    sprout::SeedRecorder recorder(problem, request);
    sprout::Rng rng(request.seed);
    while (recorder.may_continue()) {
      const double offset = rng.uniform(-p_.max_offset, p_.max_offset);
      const double cruise = rng.uniform(s.altitude.min, s.bounds.max.z());
      sprout::Waypoints controls(m);
      for (std::size_t k = 0; k < m; ++k) {
        const double t = static_cast<double>(k) / static_cast<double>(m - 1);
        const double bend = std::sin(std::numbers::pi * t);  // 0 at both ends
        sprout::Vec3 p =
            s.start + t * along + offset * bend * (1 + p_.jitter * rng.normal()) * side;
        p.z() += (cruise - p.z()) * bend;
        controls[k] = p.cwiseMax(s.bounds.min).cwiseMin(s.bounds.max);
      }
      controls.front() = s.start;  // the ends are pinned
      controls.back() = s.target;
      recorder.offer_controls(controls);
      recorder.end_iteration();
    }
    return recorder.finish();
  }

 private:
  DetourParams p_;
};

// The options, each declared once: its name, the field it sets, its range and its help; the
// default is the field's in DetourParams. `sprout list` shows them and `--set name=value` sets
// them.
inline sprout::OptionTable<DetourParams> detour_options() {
  sprout::OptionTable<DetourParams> table;
  table.real("max_offset", &DetourParams::max_offset, 0, 5000, "largest sideways bend, m")
      .real("jitter", &DetourParams::jitter, 0, 1, "relative noise on each control point's bend");
  return table;
}

// The registry entry: a name, a line of description, capabilities, the options and the factory,
// which makes the seeder from the DetourParams the options set.
inline sprout::SeederInfo detour_seeder_info() {
  const auto table = detour_options();
  return {"detour",
          "random sideways detours at a random cruise altitude (an example seeder)",
          {"multi_candidate", "stochastic"},
          table.specs(),
          [table](const sprout::OptionValues& o) -> std::unique_ptr<sprout::Seeder> {
            return std::make_unique<DetourSeeder>(table.apply(o));
          }};
}
