#pragma once
// The one way sprout spreads independent tasks over threads: refinement's candidates
// (refiner.cpp) and the plant-growth seeder's runs of one round. Results must not depend on the
// thread count, so tasks write only to their own index's slot, and errors surface as in a loop.
#include <cstddef>
#include <functional>

namespace sprout {

// Calls task(i) once for every i in [0, n), on up to `threads` threads (0: one per core; never
// more than n). The calling thread works too: with one thread, no thread is started at all, and
// when the system refuses a thread, fewer do the same work. Indices start in increasing order;
// after a task throws, no new index starts, and once every thread has joined, the exception of
// the lowest failed index is rethrown: the one a sequential loop would have thrown. A
// parallel_for inside a task of another runs on its calling thread alone: the outer one keeps the
// cores busy already (a refiner's finite differences inside refinement's parallel candidates).
void parallel_for(std::size_t n, std::size_t threads, const std::function<void(std::size_t)>& task);

// The threads parallel_for uses for n tasks when asked for `threads` (0: one per core).
std::size_t worker_count(std::size_t threads, std::size_t n);

// The cores this process may run on, at least 1: its CPU affinity (what a Slurm allocation, a
// cpuset or `taskset` grants), not the machine's core count, so that "one thread per core" does
// not crowd a one-CPU job on a 64-core node with 64 threads.
std::size_t available_cores();

}  // namespace sprout
