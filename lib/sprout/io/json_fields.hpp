#pragma once
// Strict, field-naming access to a JSON object: every read says which field it is, every error
// names the field (as a dotted path such as "threats[2].radius") and the problem, and fields that
// were never read are reported as unknown (with the closest known name as a hint).
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "sprout/base/types.hpp"

namespace sprout {

class JsonFields {
 public:
  // `object` must outlive this reader. Throws InputError unless it is a JSON object.
  JsonFields(const nlohmann::json& object, std::string path);

  bool has(const std::string& key) const;
  // Each reader marks the key as known. optional_* return nullopt when the key is absent or null.
  std::optional<double> optional_number(const std::string& key);
  double number(const std::string& key, double fallback);
  std::optional<long long> optional_integer(const std::string& key);
  std::optional<std::string> optional_string(const std::string& key);
  std::optional<bool> optional_bool(const std::string& key);
  std::optional<Vec3> optional_point3(const std::string& key);
  // A 2- or 3-element array (x, y[, z]); z is NaN when absent.
  std::optional<Vec3> optional_point2or3(const std::string& key);
  // A two-element [low, high] range.
  std::optional<std::pair<double, double>> optional_range(const std::string& key);
  // The raw member, for nested objects and arrays (nullptr when absent or null).
  const nlohmann::json* member(const std::string& key);
  std::string child_path(const std::string& key) const;

  // Throws InputError for the first key that was never asked for. Call after reading everything.
  void reject_unknown() const;

  const std::string& path() const { return path_; }

 private:
  double to_number(const nlohmann::json& value, const std::string& key) const;
  const nlohmann::json& object_;
  std::string path_;
  std::vector<std::string> known_;
};

// The closest of `candidates` to `word` by edit distance, or "" when none is reasonably close.
std::string closest_name(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace sprout
