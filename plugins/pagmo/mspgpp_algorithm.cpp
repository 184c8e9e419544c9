#include "sprout/pagmo/mspgpp_algorithm.hpp"

#include <pagmo/problem.hpp>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "sprout/pagmo/path_problem.hpp"
#include "sprout/pagmo/population_merge.hpp"
#include "sprout/plugins/builtin_seeders.hpp"

namespace sprout::pagmo_adapter {
namespace {

const PathProblem& path_problem_of(const pagmo::population& pop, const std::string& who) {
  const auto* udp = pop.get_problem().extract<PathProblem>();
  if (!udp) {
    throw std::invalid_argument(who + " works on sprout's PathProblem only, not on '" +
                                pop.get_problem().get_name() + "'");
  }
  return *udp;
}

// Control points as a decision vector inside the problem's bounds: a fitted spline's control
// points may stray a little outside the box (or the altitude band) while its path stays inside,
// and pagmo's algorithms assume decision vectors within the bounds.
pagmo::vector_double inside_bounds(const PathProblem& udp, const Waypoints& control_points) {
  pagmo::vector_double x = udp.to_x(control_points);
  const auto& lo = udp.model().lower();
  const auto& hi = udp.model().upper();
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
  return x;
}

}  // namespace

MspgppAlgorithm::MspgppAlgorithm() : MspgppAlgorithm(200) {}

MspgppAlgorithm::MspgppAlgorithm(std::size_t iterations, std::size_t candidates, std::uint64_t seed,
                                 OptionValues options)
    : iterations_(iterations), candidates_(candidates), seed_(seed), options_(std::move(options)) {
  if (iterations_ < 1 || candidates_ < 1) {
    throw std::invalid_argument("MspgppAlgorithm: iterations and candidates must be >= 1");
  }
  if (options_.specs().empty()) options_ = builtin_seeder_registry().default_options("mspgpp");
}

void MspgppAlgorithm::set_seed(unsigned seed) {
  seed_ = seed;
  calls_ = 0;
}

pagmo::population MspgppAlgorithm::evolve(pagmo::population pop) const {
  const PathProblem& udp = path_problem_of(pop, get_name());
  const SeederRegistry registry = builtin_seeder_registry();
  const SeedResult r =
      registry.create("mspgpp", options_)
          ->seed(udp.model().problem(),
                 SeedRequest{seed_ + calls_++, Budget{iterations_, 0, 0}, candidates_});
  last_evaluations_ = r.evaluations;
  std::vector<pagmo::vector_double> xs, fs;
  const SplineSpec& spline = udp.model().problem().spline;
  for (const Candidate& c : r.candidates) {
    // pagmo's decision vectors have one size: a candidate carried by more control points enters
    // as the spline of the problem's count that fits its path best.
    xs.push_back(
        inside_bounds(udp, c.control_points.size() == spline.control_points
                               ? c.control_points
                               : fit_to_samples(c.path, spline.control_points, spline.degree)));
    fs.push_back(pop.get_problem().fitness(xs.back()));
  }
  last_entered_ = merge_into(pop, xs, fs);
  return pop;
}

std::string MspgppAlgorithm::get_extra_info() const {
  std::ostringstream s;
  s << "\tGrowth runs per evolve: " << iterations_ << "\n\tCandidates: " << candidates_
    << "\n\tSeed: " << seed_ << " (+1 per call)\n\tOptions: " << options_.to_json().dump() << "\n";
  return s.str();
}

}  // namespace sprout::pagmo_adapter
