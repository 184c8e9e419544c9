#pragma once
// Which of a manifest's n tasks one `sprout batch run` runs: all, a shard I/N (the contiguous
// block [floor(I*n/N), floor((I+1)*n/N)), so that N shards cover every task exactly once and
// differ in size by at most one), one task by index, or the shard a Slurm array task is
// (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN of SLURM_ARRAY_TASK_COUNT).
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace sprout {

struct Shard {
  std::size_t index = 0, count = 1;  // 0 <= index < count
};

// [first, last) of the task indices.
struct TaskRange {
  std::size_t first = 0, last = 0;
};

TaskRange shard_range(std::size_t tasks, const Shard& shard);

// "I/N"; throws InputError(option, ...) for anything else or I >= N.
Shard parse_shard(const std::string& text, const std::string& option = "--shard");

// The shard of a Slurm array task, from the environment `lookup` reads (getenv's contract:
// null when unset); nullopt when SLURM_ARRAY_TASK_ID is unset. Throws InputError naming the
// variable when one is not a whole number, SLURM_ARRAY_TASK_COUNT is missing, or the task lies
// outside the array.
std::optional<Shard> shard_from_slurm(const std::function<const char*(const char*)>& lookup);

}  // namespace sprout
