#pragma once
// How far a batch is: its tasks counted done, failed and missing against the manifest (`sprout
// batch status DIR`).
#include <filesystem>
#include <string>
#include <vector>

#include "sprout/batch/manifest.hpp"

namespace sprout {

struct BatchStatus {
  std::size_t tasks = 0, done = 0, failed = 0, missing = 0;
  std::vector<std::string> failed_keys, missing_keys;  // in manifest order, all of them
  bool complete() const { return done == tasks; }
};

BatchStatus batch_status(const Manifest& manifest, const std::filesystem::path& folder);

}  // namespace sprout
