#include "rrt/rrt_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sprout::rrt {
namespace {

// A uniform point of the box whose altitude lies in the band: x and y over the box, z over the
// part of the band (read against the ground under x, y when the band is terrain-relative) that
// the box and the terrain clearance leave. Where nothing is left the point stays at the floor; the
// clearance check then refuses whatever grows toward it.
Vec3 sample_in_band(const Scenario& s, Rng& rng) {
  const Bounds& b = s.bounds;
  const double x = rng.uniform(b.min.x(), b.max.x());
  const double y = rng.uniform(b.min.y(), b.max.y());
  const double ground = s.ground(x, y);
  const double datum = s.altitude.reference == AltitudeReference::terrain ? ground : 0.0;
  double low = std::max(b.min.z(), datum + s.altitude.min);
  if (s.terrain) low = std::max(low, ground + s.uav.safe_radius);
  const double high = std::min(b.max.z(), datum + s.altitude.max);
  const double u = rng.uniform();  // drawn either way, so the stream does not depend on the band
  return {x, y, high > low ? low + (high - low) * u : low};
}

// Brute force: at most max_samples nodes, a few thousand squared distances per query are cheaper
// than keeping a spatial index up to date.
std::size_t nearest(const Waypoints& nodes, const Vec3& p) {
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const double d2 = (nodes[i] - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

Waypoints path_to_root(const RrtTree& tree, std::size_t leaf) {
  Waypoints path;
  for (std::size_t i = leaf; i != 0; i = tree.parent[i]) path.push_back(tree.nodes[i]);
  path.push_back(tree.nodes[0]);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

RrtParams with_derived_step(RrtParams params, const Scenario& scenario) {
  if (params.step == 0) params.step = scaled_from_paper(kPaperRrtStep, scale_of(scenario));
  return params;
}

RrtTree build_tree(const Scenario& scenario, const ObstacleModel& obstacles, const RrtParams& given,
                   Rng& rng) {
  if (!(given.step >= 0) || !std::isfinite(given.step)) {
    throw std::invalid_argument("rrt: step must be >= 0 (0: derived) and finite");
  }
  const RrtParams params = with_derived_step(given, scenario);
  if (params.max_samples == 0) throw std::invalid_argument("rrt: max_samples must be positive");
  if (!(params.goal_bias >= 0 && params.goal_bias <= 1)) {
    throw std::invalid_argument("rrt: goal_bias must be in [0, 1]");
  }
  const Vec3& target = scenario.target;
  RrtTree tree;
  tree.nodes.reserve(params.max_samples + 2);
  tree.parent.reserve(params.max_samples + 2);
  tree.nodes.push_back(scenario.start);
  tree.parent.push_back(0);

  // Connects node i to the target when it lies within one step and the edge is clear (a node grown
  // onto the target itself, by a goal-biased sample, is the end already).
  auto try_reach_target = [&](std::size_t i) {
    if (tree.nodes[i] == target) {
      tree.path = path_to_root(tree, i);
      return true;
    }
    if ((target - tree.nodes[i]).norm() > params.step) return false;
    if (!obstacles.segment_clear(tree.nodes[i], target)) return false;
    tree.nodes.push_back(target);
    tree.parent.push_back(i);
    tree.path = path_to_root(tree, tree.nodes.size() - 1);
    return true;
  };

  if (try_reach_target(0)) return tree;
  while (tree.samples < params.max_samples) {
    ++tree.samples;
    const bool toward_goal = rng.uniform() < params.goal_bias;
    const Vec3 sample = toward_goal ? target : sample_in_band(scenario, rng);
    const std::size_t from = nearest(tree.nodes, sample);
    const Vec3 delta = sample - tree.nodes[from];
    const double distance = delta.norm();
    if (distance == 0) continue;  // the sample is a node already: nothing to grow
    const Vec3 to = distance <= params.step
                        ? sample
                        : Vec3(tree.nodes[from] + delta * (params.step / distance));
    if (!obstacles.segment_clear(tree.nodes[from], to)) continue;
    tree.nodes.push_back(to);
    tree.parent.push_back(from);
    if (try_reach_target(tree.nodes.size() - 1)) return tree;
  }
  return tree;
}

}  // namespace sprout::rrt
