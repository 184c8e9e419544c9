// A plugin built against the installed package only; run_consumer.cmake loads it into the
// installed `sprout` with --plugin. Its term: level flight, the sum of squared height changes.
#include <memory>

#include "sprout/extension/plugin.hpp"

namespace {

class LevelFlight final : public sprout::CostTerm {
 public:
  std::string name() const override { return "level_flight"; }
  bool has_gradient() const override { return true; }
  std::string description() const override { return "sum of squared height changes, 100 m^2"; }
  double value(const sprout::Scenario& s, const sprout::Waypoints& p) const override {
    return surrogate(s, p, nullptr);
  }
  double surrogate(const sprout::Scenario&, const sprout::Waypoints& p,
                   sprout::Waypoints* grad) const override {
    double sum = 0;
    for (std::size_t j = 0; j + 1 < p.size(); ++j) {
      const double dz = p[j + 1].z() - p[j].z();
      sum += dz * dz / 100;
      if (grad) {
        (*grad)[j].z() -= 2 * dz / 100;
        (*grad)[j + 1].z() += 2 * dz / 100;
      }
    }
    return sum;
  }
};

void register_level_flight(sprout::PluginHost& host) {
  host.add_cost_term(std::make_shared<LevelFlight>(), 1.0);
}

}  // namespace

SPROUT_PLUGIN("level_flight", register_level_flight)
