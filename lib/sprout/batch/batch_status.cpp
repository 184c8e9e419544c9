#include "sprout/batch/batch_status.hpp"

#include "sprout/batch/result_store.hpp"

namespace sprout {

BatchStatus batch_status(const Manifest& manifest, const std::filesystem::path& folder) {
  BatchStatus s;
  for (const auto& e : manifest.entries) {
    ++s.tasks;
    switch (read_stored_result(batch_result_file(folder, e.key)).state) {
      case StoredResult::State::done:
        ++s.done;
        break;
      case StoredResult::State::failed:
        ++s.failed;
        s.failed_keys.push_back(e.key);
        break;
      case StoredResult::State::missing:
        ++s.missing;
        s.missing_keys.push_back(e.key);
        break;
    }
  }
  return s;
}

}  // namespace sprout
