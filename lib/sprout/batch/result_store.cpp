#include "sprout/batch/result_store.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <fstream>
#include <sstream>

#include "sprout/base/input_error.hpp"

namespace sprout {
namespace {

namespace fs = std::filesystem;

// ".<name>.tmp-<host>-<pid>-<n>": hidden, never ending in ".json", and naming its writer, so
// that a later run can tell a dead process's leftovers from a live one's work.
fs::path temporary_for(const fs::path& file) {
  static std::atomic<unsigned long> counter{0};
  // Appended piece by piece: GCC 12's -Wrestrict misreads the chain of operator+ here.
  std::string name(1, '.');
  name.append(file.filename().string());
  name.append(".tmp-");
  name.append(host_name());
  name.append("-");
  name.append(std::to_string(::getpid()));
  name.append("-");
  name.append(std::to_string(counter++));
  return file.parent_path() / name;
}

}  // namespace

fs::path batch_manifest_file(const fs::path& folder) {
  return folder / "manifest.jsonl";
}
fs::path batch_tasks_folder(const fs::path& folder) {
  return folder / "tasks";
}
fs::path batch_result_file(const fs::path& folder, const std::string& key) {
  return batch_tasks_folder(folder) / (key + ".json");
}

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "localhost";
  return name;
}

void write_file_whole(const fs::path& file, const std::string& text, const std::string& option) {
  const fs::path temp = temporary_for(file);
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(option, "cannot write '" + file.string() + "'");
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::error_code ignored;
      fs::remove(temp, ignored);
      throw InputError(option, "cannot write '" + file.string() + "' (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(temp, file, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw InputError(option, "cannot write '" + file.string() + "': " + ec.message());
  }
}

StoredResult read_stored_result(const fs::path& file) {
  StoredResult r;
  std::ifstream in(file, std::ios::binary);
  if (!in) return r;
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return r;
  const auto task = j.find("task");
  if (task == j.end() || !task->is_object()) return r;
  const auto status = task->find("status");
  if (status == task->end() || !status->is_string()) return r;
  if (*status == "done") {
    r.state = StoredResult::State::done;
  } else if (*status == "failed") {
    r.state = StoredResult::State::failed;
  } else {
    return r;
  }
  r.document = std::move(j);
  return r;
}

void remove_stale_temporaries(const fs::path& folder, const std::string& host) {
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::string marker = ".tmp-" + host + "-";
    const auto at = name.rfind(marker);
    if (name.empty() || name[0] != '.' || at == std::string::npos) continue;
    const std::string rest = name.substr(at + marker.size());  // "<pid>-<n>"
    const auto dash = rest.find('-');
    if (dash == std::string::npos || dash == 0) continue;
    pid_t pid = 0;
    try {
      pid = static_cast<pid_t>(std::stol(rest.substr(0, dash)));
    } catch (const std::exception&) {
      continue;
    }
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to judge
    std::error_code ignored;
    fs::remove(it->path(), ignored);
  }
}

}  // namespace sprout
