#include "sprout/batch/task_selection.hpp"

#include "sprout/base/input_error.hpp"

namespace sprout {
namespace {

// A whole number written in decimal digits only; nullopt for anything else.
std::optional<std::size_t> whole(const std::string& text) {
  if (text.empty() || text.size() > 18) return std::nullopt;
  std::size_t value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + static_cast<std::size_t>(c - '0');
  }
  return value;
}

}  // namespace

TaskRange shard_range(std::size_t tasks, const Shard& shard) {
  // In 128 bits so that index * tasks cannot overflow for any size_t pair.
  __extension__ typedef unsigned __int128 Wide;
  const auto bound = [&](std::size_t i) {
    return static_cast<std::size_t>(static_cast<Wide>(i) * tasks / shard.count);
  };
  return {bound(shard.index), bound(shard.index + 1)};
}

Shard parse_shard(const std::string& text, const std::string& option) {
  const auto slash = text.find('/');
  const auto index = whole(text.substr(0, slash));
  const auto count = slash == std::string::npos ? std::nullopt : whole(text.substr(slash + 1));
  if (!index || !count) throw InputError(option, "expects I/N, e.g. 0/4, got '" + text + "'");
  if (*count == 0) throw InputError(option, "N must be at least 1, got '" + text + "'");
  if (*index >= *count) {
    throw InputError(option, "I counts from 0 and must be below N, got '" + text + "'");
  }
  return {*index, *count};
}

std::optional<Shard> shard_from_slurm(const std::function<const char*(const char*)>& lookup) {
  const char* id = lookup("SLURM_ARRAY_TASK_ID");
  if (!id) return std::nullopt;
  const auto read = [&](const char* name, const char* value) {
    const auto number = whole(value);
    if (!number) {
      throw InputError(name, std::string("must be a whole number, got '") + value + "'");
    }
    return *number;
  };
  const char* min = lookup("SLURM_ARRAY_TASK_MIN");
  const char* count = lookup("SLURM_ARRAY_TASK_COUNT");
  if (!count) {
    throw InputError("SLURM_ARRAY_TASK_COUNT",
                     "is not set, though SLURM_ARRAY_TASK_ID is (give --shard I/N)");
  }
  const std::size_t task = read("SLURM_ARRAY_TASK_ID", id);
  const std::size_t first = min ? read("SLURM_ARRAY_TASK_MIN", min) : 0;
  const std::size_t tasks = read("SLURM_ARRAY_TASK_COUNT", count);
  if (task < first || task - first >= tasks) {
    throw InputError("SLURM_ARRAY_TASK_ID",
                     std::string(id) + " is outside the array (SLURM_ARRAY_TASK_MIN " +
                         std::to_string(first) + ", SLURM_ARRAY_TASK_COUNT " +
                         std::to_string(tasks) + ")");
  }
  return Shard{task - first, tasks};
}

}  // namespace sprout
