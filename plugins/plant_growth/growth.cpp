// One growth run (paper §III-A steps 1-6; §III-B and §III-C as switches). The tree is a list of
// nodes; the nodes still growing are the bud tips, one per branch.
#include "plant_growth/growth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "plant_growth/avoidance_cone.hpp"
#include "plant_growth/growth_scale.hpp"
#include "plant_growth/light_field.hpp"
#include "sprout/path/obstacle_model.hpp"

namespace sprout::plant_growth {
namespace {

constexpr std::size_t kNoParent = std::numeric_limits<std::size_t>::max();
constexpr double kReached = 1e-9;  // step 5: a node this close to the target is the target

struct Node {
  Vec3 position;
  std::size_t parent;
  int age;       // growths (attempted) of the branch so far
  Vec3 last;     // unit vector of the growth that made this node: G_Last of eq. 17
  double light;  // light at the node, the bud's rank (LightField::bud_light)
  bool alive;    // a bud tip that may still grow
};

Vec3 unit(const Vec3& v) {
  const double n = v.norm();
  return n > 0 ? Vec3(v / n) : Vec3::Zero();
}

// The parameters as given (lengths >= 0, 0: derived), with the derived lengths filled in.
GrowthParams derived_and_checked(const GrowthParams& p, const Scenario& scenario) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("plant growth: ") + what);
  };
  require(std::isfinite(p.search_radius) && p.search_radius >= 0, "search_radius must be >= 0");
  require(std::isfinite(p.bond) && p.bond >= 0, "bond must be >= 0");
  require(std::isfinite(p.step) && p.step >= 0, "step must be >= 0");
  require(p.branch_age > 0, "branch_age must be > 0");
  const GrowthParams d = with_derived_lengths(p, scale_of(scenario));
  require(d.search_radius > 0 && d.bond > 0 && d.step > 0,
          "the scenario gives no positive search_radius, bond and step: set them");
  return d;
}

class Run {
 public:
  Run(const Scenario& scenario, const GrowthParams& params, const ObstacleModel& model,
      const CubeLattice& lattice, const ThreatLookup& lookup, Rng& rng,
      const std::function<bool()>& stop)
      : s_(scenario),
        p_(params),
        stop_(stop),
        rng_(rng),
        model_(model),
        lookup_(lookup),
        field_(model_, lattice, lookup, params.shadow_factor, params.danger_shadow) {}

  GrowthOutcome run() {
    GrowthOutcome out;
    const Vec3& start = s_.start;
    // Step 1: one bud at the start, its "previous growth" pointing at the target.
    add(start, kNoParent, 0, unit(s_.target - start));
    std::optional<std::size_t> reached;
    if ((s_.target - start).norm() <= kReached) reached = 0;
    while (!reached && out.cycles < p_.max_cycles && !(stop_ && stop_())) {
      if (!rank_buds()) break;  // every bud is dead: the run failed
      ++out.cycles;
      for (std::size_t b : growing_) {
        reached = grow_bud(b);
        if (reached) break;
      }
    }
    out.nodes = nodes_.size() - 1;
    out.light_evaluations = field_.evaluations();
    if (reached) out.path = read_path(*reached);
    return out;
  }

 private:
  struct Growth {
    Vec3 position, direction;
  };

  std::size_t add(const Vec3& position, std::size_t parent, int age, const Vec3& last) {
    nodes_.push_back(Node{position, parent, age, last, field_.bud_light(position), true});
    tips_.push_back(nodes_.size() - 1);
    return nodes_.size() - 1;
  }

  // Step 3's selection: drops dead buds (age > max_age), then keeps the max_buds brightest tips
  // (ties: the older node first) in growing_; the others age in place. False when no bud is
  // alive.
  bool rank_buds() {
    std::erase_if(tips_, [&](std::size_t i) {
      Node& n = nodes_[i];
      if (n.age > p_.max_age) n.alive = false;
      return !n.alive;
    });
    if (tips_.empty()) return false;
    growing_ = tips_;
    const std::size_t k = std::min(p_.max_buds, growing_.size());
    std::partial_sort(growing_.begin(), growing_.begin() + static_cast<std::ptrdiff_t>(k),
                      growing_.end(), [&](std::size_t a, std::size_t b) {
                        if (nodes_[a].light != nodes_[b].light) {
                          return nodes_[a].light > nodes_[b].light;
                        }
                        return a < b;
                      });
    // A tip that waits this cycle ages too: otherwise buds outranked for ever would live until
    // max_cycles, and a run toward an unreachable target would take far longer to give up.
    for (std::size_t r = k; r < growing_.size(); ++r) ++nodes_[growing_[r]].age;
    growing_.resize(k);
    return true;
  }

  // Steps 2-5 for one bud: light, growth toward the brightest cube (or the next ones when that
  // growth is blocked), branching. Returns the node that reached the target, if any.
  std::optional<std::size_t> grow_bud(std::size_t index) {
    const Node bud = nodes_[index];   // a copy: add() may reallocate nodes_
    field_.illuminate(bud.position);  // step 2, eqs. 13-15
    cone_ = p_.avoidance_cone ? nearest_cone(model_, bud.position, lookup_.danger->at(bud.position))
                              : std::nullopt;

    std::optional<Growth> grown;
    const Vec3 to_target = s_.target - bud.position;
    // The last growth is clipped to land exactly on the target.
    if (to_target.norm() <= p_.step && model_.segment_clear(bud.position, s_.target)) {
      grown = Growth{s_.target, unit(to_target)};
    }
    // The growth cube: the brightest, or one of the `choice_pool` brightest drawn by eq. 16, so
    // that the runs of one seeding differ; then the others, brightest first, while blocked.
    if (!grown && field_.lit_count() > 0) {
      const std::size_t first = field_.draw_among_brightest(p_.choice_pool, rng_);
      grown = attempt(bud, field_.centre(field_.brightest(first)));
      for (std::size_t r = 0; !grown && r < field_.lit_count(); ++r) {
        if (r != first) grown = attempt(bud, field_.centre(field_.brightest(r)));
      }
    }
    const int age = bud.age + 1;
    if (grown) {
      nodes_[index].alive = false;  // the new node is the branch's tip now
      const std::size_t tip = add(grown->position, index, age, grown->direction);
      if ((grown->position - s_.target).norm() <= kReached) return tip;
    } else {
      nodes_[index].age = age;  // a blocked bud ages in place
    }

    // Step 3, eq. 16: every branch_age growths, with probability branch_probability, a new bud
    // grows from this bud's position toward a cube drawn with probability Lsum / sum Lsum.
    if (age % p_.branch_age == 0 && rng_.uniform() < p_.branch_probability) {
      if (const auto cube = field_.draw(rng_)) {
        if (const auto branch = attempt(bud, field_.centre(*cube))) {
          const std::size_t tip = add(branch->position, index, age, branch->direction);
          if ((branch->position - s_.target).norm() <= kReached) return tip;
        }
      }
    }
    return std::nullopt;
  }

  // Step 4, eq. 17, and the growth of step 5 toward a cube centre; nullopt when blocked.
  // [decision] Eq. 17 is applied to unit vectors: as printed, |G_L| is at most d (tens of metres),
  // |G_R| is the distance to the target (up to a kilometre) and G_Last is whatever the last cycle
  // produced, so the weights K1..K3 would not weigh directions at all; on unit vectors they do.
  std::optional<Growth> attempt(const Node& bud, const Vec3& cube_centre) {
    const Vec3& b = bud.position;
    const Vec3 g = p_.k1 * unit(cube_centre - b) + p_.k2 * unit(s_.target - b) + p_.k3 * bud.last;
    Vec3 direction = unit(g);
    if (direction.isZero()) return std::nullopt;
    // §III-C, eqs. 19-28: leave the nearest threat's avoidance cone.
    if (cone_) direction = steer_out_of_cone(*cone_, direction, s_.target - b, rng_);
    const Vec3 next = b + p_.step * direction;
    if (!model_.segment_clear(b, next)) return std::nullopt;
    return Growth{next, direction};
  }

  // Step 6: back through the parents, start ... target, without repeated points.
  Waypoints read_path(std::size_t tip) const {
    Waypoints path;
    for (std::size_t i = tip; i != kNoParent; i = nodes_[i].parent) {
      if (path.empty() || path.back() != nodes_[i].position) path.push_back(nodes_[i].position);
    }
    std::reverse(path.begin(), path.end());
    if (path.size() == 1) path.push_back(s_.target);  // start on the target: a path has n >= 2
    path.back() = s_.target;  // within kReached of it already: make it exact
    return path;
  }

  const Scenario& s_;
  const GrowthParams& p_;
  const std::function<bool()>& stop_;
  Rng& rng_;
  const ObstacleModel& model_;
  const ThreatLookup& lookup_;
  LightField field_;
  std::vector<Node> nodes_;
  std::vector<std::size_t> tips_;      // live bud tips (and some dead ones until the next ranking)
  std::vector<std::size_t> growing_;   // the tips that grow this cycle, brightest first
  std::optional<AvoidanceCone> cone_;  // the current bud's cone, when avoidance_cone is on
};

}  // namespace

Grower::Grower(const Scenario& scenario, const GrowthParams& params)
    : scenario_(scenario),
      params_(derived_and_checked(params, scenario)),
      model_(scenario, params.threat_sphere),
      lattice_(params_.search_radius, params_.bond),
      lookup_(model_, params_.search_radius, params_.bond,
              params_.danger_shadow || params_.avoidance_cone) {}

GrowthOutcome Grower::grow(Rng& rng, std::size_t max_cycles) const {
  GrowthParams params = params_;
  if (max_cycles > 0) params.max_cycles = std::min(params.max_cycles, max_cycles);
  return Run(scenario_, params, model_, lattice_, lookup_, rng, stop_).run();
}

GrowthOutcome Grower::grow_through(Rng& rng, const Vec3& patch, std::size_t max_cycles) const {
  GrowthParams params = params_;
  if (max_cycles > 0) params.max_cycles = std::min(params.max_cycles, max_cycles);
  // Each leg is a run of its own between its own ends: the light field and the growth read the
  // light source from the scenario, so each leg sees a copy with that leg's start and target.
  GrowthOutcome out;
  Vec3 from = scenario_.start;
  for (const Vec3& to : {patch, scenario_.target}) {
    Scenario leg = scenario_;
    leg.start = from;
    leg.target = to;
    const ObstacleModel model(leg, params.threat_sphere);
    const GrowthOutcome part = Run(leg, params, model, lattice_, lookup_, rng, stop_).run();
    out.cycles += part.cycles;
    out.nodes += part.nodes;
    out.light_evaluations += part.light_evaluations;
    if (!part.path) {
      out.path.reset();
      return out;
    }
    if (!out.path) {
      out.path = part.path;
    } else {
      out.path->insert(out.path->end(), part.path->begin() + 1, part.path->end());
    }
    from = to;
  }
  return out;
}

GrowthOutcome grow(const Scenario& scenario, const GrowthParams& params, Rng& rng) {
  return Grower(scenario, params).grow(rng);
}

}  // namespace sprout::plant_growth
