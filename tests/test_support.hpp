#pragma once
// Helpers shared by the test suites: temporary files and the optional shared data.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace sprout::test {

// A fresh directory under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("sprout-test-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path file(const std::string& name) const { return path_ / name; }

  std::filesystem::path write(const std::string& name, const std::string& text) const {
    auto p = file(name);
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// Every word is in the message (each missing one is its own failed check).
inline void check_holds_every_word(const std::string& message,
                                   const std::vector<std::string>& words) {
  for (const auto& w : words) {
    CAPTURE(w);
    CHECK(contains(message, w));
  }
}

// The shared DEM, or an empty path when this checkout has no ../shared/data (a user's clone).
// Callers print "SKIPPED: ..." and return, which CTest reports as a skip.
inline std::filesystem::path shared_dem() {
  std::filesystem::path p = std::filesystem::path(SPROUT_SHARED_DATA_DIR) / "ChrismasTerrain.tif";
  return std::filesystem::exists(p) ? p : std::filesystem::path{};
}

#define SPROUT_SKIP_WITHOUT_SHARED_DEM(var)                                             \
  const auto var = ::sprout::test::shared_dem();                                        \
  if (var.empty()) {                                                                    \
    MESSAGE("SKIPPED: ../shared/data/ChrismasTerrain.tif is not beside this checkout"); \
    return;                                                                             \
  }

}  // namespace sprout::test
