#pragma once
// Merging newcomers into a pagmo population: the best N of members and newcomers stay, the
// newcomers taking the places of the members that drop out (so the population keeps its size,
// its problem's evaluation count and its champion record).
#include <pagmo/population.hpp>
#include <pagmo/types.hpp>

#include <vector>

namespace sprout::pagmo_adapter {

// Indices of `fitnesses` (of pop's problem), best first: for one objective, pagmo's constrained
// ordering (feasible first by c_tol, then by objective; plain objective order without
// constraints); for several, feasible first, then non-dominated rank and crowding
// (pagmo::sort_population_mo).
std::vector<pagmo::pop_size_t> best_first(const pagmo::problem& problem,
                                          const std::vector<pagmo::vector_double>& fitnesses);

// Newcomers (decision vectors with their fitness in pop's problem) enter pop in place of worse
// members; an empty population takes them all. Returns how many entered.
std::size_t merge_into(pagmo::population& pop, const std::vector<pagmo::vector_double>& xs,
                       const std::vector<pagmo::vector_double>& fs);

}  // namespace sprout::pagmo_adapter
