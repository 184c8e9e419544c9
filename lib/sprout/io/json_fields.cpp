#include "sprout/io/json_fields.hpp"

#include <algorithm>
#include <cmath>

#include "sprout/base/input_error.hpp"

namespace sprout {
namespace {

std::string type_name(const nlohmann::json& v) {
  return v.type_name();
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t above = row[j];
      std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string closest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& candidate : candidates) {
    std::size_t d = edit_distance(word, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  return best;
}

JsonFields::JsonFields(const nlohmann::json& object, std::string path)
    : object_(object), path_(std::move(path)) {
  if (!object_.is_object()) {
    throw InputError(path_.empty() ? "scenario" : path_,
                     "expected a JSON object, got " + type_name(object_));
  }
}

std::string JsonFields::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool JsonFields::has(const std::string& key) const {
  auto it = object_.find(key);
  return it != object_.end() && !it->is_null();
}

const nlohmann::json* JsonFields::member(const std::string& key) {
  known_.push_back(key);
  auto it = object_.find(key);
  if (it == object_.end() || it->is_null()) return nullptr;
  return &*it;
}

double JsonFields::to_number(const nlohmann::json& value, const std::string& key) const {
  if (!value.is_number()) {
    throw InputError(child_path(key), "expected a number, got " + type_name(value));
  }
  double x = value.get<double>();
  if (!std::isfinite(x)) throw InputError(child_path(key), "must be a finite number");
  return x;
}

std::optional<double> JsonFields::optional_number(const std::string& key) {
  const auto* v = member(key);
  if (!v) return std::nullopt;
  return to_number(*v, key);
}

double JsonFields::number(const std::string& key, double fallback) {
  return optional_number(key).value_or(fallback);
}

std::optional<long long> JsonFields::optional_integer(const std::string& key) {
  const auto* v = member(key);
  if (!v) return std::nullopt;
  double x = to_number(*v, key);
  if (x != std::floor(x) || std::fabs(x) > 9.0e15) {
    throw InputError(child_path(key), "expected a whole number, got " + v->dump());
  }
  return static_cast<long long>(x);
}

std::optional<std::string> JsonFields::optional_string(const std::string& key) {
  const auto* v = member(key);
  if (!v) return std::nullopt;
  if (!v->is_string()) {
    throw InputError(child_path(key), "expected a string, got " + type_name(*v));
  }
  return v->get<std::string>();
}

std::optional<bool> JsonFields::optional_bool(const std::string& key) {
  const auto* v = member(key);
  if (!v) return std::nullopt;
  if (!v->is_boolean()) {
    throw InputError(child_path(key), "expected true or false, got " + type_name(*v));
  }
  return v->get<bool>();
}

std::optional<Vec3> JsonFields::optional_point3(const std::string& key) {
  const auto* v = member(key);
  if (!v) return std::nullopt;
  if (!v->is_array() || v->size() != 3) {
    throw InputError(child_path(key), "expected an array [x, y, z] of three numbers");
  }
  Vec3 p;
  for (int i = 0; i < 3; ++i) p[i] = to_number((*v)[i], key + "[" + std::to_string(i) + "]");
  return p;
}

std::optional<Vec3> JsonFields::optional_point2or3(const std::string& key) {
  const auto* v = member(key);
  if (!v) return std::nullopt;
  if (!v->is_array() || (v->size() != 2 && v->size() != 3)) {
    throw InputError(child_path(key), "expected an array [x, y] or [x, y, z] of numbers");
  }
  Vec3 p(0, 0, std::nan(""));
  for (std::size_t i = 0; i < v->size(); ++i) {
    p[static_cast<int>(i)] = to_number((*v)[i], key + "[" + std::to_string(i) + "]");
  }
  return p;
}

std::optional<std::pair<double, double>> JsonFields::optional_range(const std::string& key) {
  const auto* v = member(key);
  if (!v) return std::nullopt;
  if (!v->is_array() || v->size() != 2) {
    throw InputError(child_path(key), "expected an array [low, high] of two numbers");
  }
  return std::make_pair(to_number((*v)[0], key + "[0]"), to_number((*v)[1], key + "[1]"));
}

void JsonFields::reject_unknown() const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (std::find(known_.begin(), known_.end(), it.key()) != known_.end()) continue;
    std::string hint = closest_name(it.key(), known_);
    std::string problem = "unknown field";
    if (!hint.empty()) problem += " (did you mean '" + hint + "'?)";
    // An empty key would leave the message without a field name.
    throw InputError(child_path(it.key().empty() ? "\"\"" : it.key()), problem);
  }
}

}  // namespace sprout
