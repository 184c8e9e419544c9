// Generated terrain: a sum of Gaussian hills, reproducible from a seed on every platform.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "sprout/base/input_error.hpp"
#include "sprout/scenario/terrain_sources.hpp"

namespace sprout {
namespace {

// A larger grid is almost certainly a typo in cell_size, and would take gigabytes.
constexpr double kMaxGridNodes = 50e6;
// Every hill is summed at every node: 2e9 terms take a few seconds. Each hill also keeps a profile
// along both axes (8 bytes a node): 25 million of those are 200 MB.
constexpr double kMaxHillTerms = 2e9;
constexpr double kMaxProfileNodes = 25e6;

// splitmix64 (Steele, Lea & Flood, 2014): tiny, fast, and its output is fixed by its definition,
// so a seed means the same terrain with every compiler and standard library.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

  // The top 53 bits scaled by 2^-53: every value is exact in a double, and 1.0 is never reached.
  double unit() { return static_cast<double>(next() >> 11) / 9007199254740992.0; }

  double between(double lo, double hi) { return lo + (hi - lo) * unit(); }

 private:
  std::uint64_t state_;
};

struct Hill {
  double centre_x, centre_y, width, amplitude;
};

std::string text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void require(bool ok, const std::string& field, const std::string& problem) {
  if (!ok) throw InputError("terrain." + field, problem);
}

void validate(const SyntheticTerrainSpec& spec) {
  require(std::isfinite(spec.x_min) && std::isfinite(spec.x_max), "x_max",
          "the box's x bounds must be finite");
  require(std::isfinite(spec.y_min) && std::isfinite(spec.y_max), "y_max",
          "the box's y bounds must be finite");
  require(spec.x_max > spec.x_min, "x_max",
          "must be greater than x_min (" + text(spec.x_min) + "), got " + text(spec.x_max));
  require(spec.y_max > spec.y_min, "y_max",
          "must be greater than y_min (" + text(spec.y_min) + "), got " + text(spec.y_max));
  require(std::isfinite(spec.cell_size) && spec.cell_size > 0, "cell_size",
          "must be a positive number of metres, got " + text(spec.cell_size));
  require(spec.hills >= 1, "hills", "must be at least 1, got " + std::to_string(spec.hills));
  require(std::isfinite(spec.max_height) && spec.max_height >= 0, "max_height",
          "must be a finite height >= 0, got " + text(spec.max_height));
}

// Nodes needed along one side so that the grid reaches at least to the box's far edge. The small
// allowance keeps an extent that is a whole number of cells but for rounding (21 / 0.7 is
// 30.000000000000004) from growing a needless extra node.
double nodes_along(double extent, double cell) {
  const double cells = std::ceil(extent / cell - 1e-9);
  return std::max(cells, 1.0) + 1.0;
}

std::vector<Hill> draw_hills(const SyntheticTerrainSpec& spec) {
  const double width = spec.x_max - spec.x_min;
  const double depth = spec.y_max - spec.y_min;
  const double smaller_side = std::min(width, depth);
  SplitMix64 rng(spec.seed);
  std::vector<Hill> hills(static_cast<std::size_t>(spec.hills));
  for (Hill& hill : hills) {
    // The draw order is part of what a seed means: changing it changes every generated map.
    hill.centre_x = rng.between(spec.x_min, spec.x_max);
    hill.centre_y = rng.between(spec.y_min, spec.y_max);
    hill.width = rng.between(0.05, 0.20) * smaller_side;
    hill.amplitude = rng.between(0.3, 1.0);
  }
  return hills;
}

// exp(-(p - centre)^2 / (2 width^2)) at each node p along one axis. A Gaussian hill is the product
// of two such profiles, so the grid costs one exp per node per axis, not per node.
std::vector<double> gaussian_profile(double centre, double width, double origin, double cell,
                                     std::size_t nodes) {
  std::vector<double> profile(nodes);
  for (std::size_t i = 0; i < nodes; ++i) {
    const double d = (origin + cell * static_cast<double>(i) - centre) / width;
    profile[i] = std::exp(-0.5 * d * d);
  }
  return profile;
}

// The raw sum of all hills at every node, row-major, row 0 at y_min.
std::vector<float> sum_of_hills(const std::vector<Hill>& hills, const SyntheticTerrainSpec& spec,
                                std::size_t rows, std::size_t cols) {
  std::vector<std::vector<double>> along_x, along_y;
  for (const Hill& hill : hills) {
    along_x.push_back(
        gaussian_profile(hill.centre_x, hill.width, spec.x_min, spec.cell_size, cols));
    along_y.push_back(
        gaussian_profile(hill.centre_y, hill.width, spec.y_min, spec.cell_size, rows));
  }
  std::vector<float> heights(rows * cols);
  std::vector<double> row_sum(cols);
  for (std::size_t r = 0; r < rows; ++r) {
    std::fill(row_sum.begin(), row_sum.end(), 0.0);
    for (std::size_t k = 0; k < hills.size(); ++k) {
      const double row_factor = hills[k].amplitude * along_y[k][r];
      for (std::size_t c = 0; c < cols; ++c) row_sum[c] += row_factor * along_x[k][c];
    }
    std::copy(row_sum.begin(), row_sum.end(),
              heights.begin() + static_cast<std::ptrdiff_t>(r * cols));
  }
  return heights;
}

// Shift the lowest node to 0 and scale the highest to max_height. Dividing before multiplying
// makes the highest node (h - lo) / (hi - lo) == 1 exactly, so it becomes max_height exactly.
void normalise(std::vector<float>& heights, double max_height) {
  const auto [lowest, highest] = std::minmax_element(heights.begin(), heights.end());
  const double lo = *lowest, range = static_cast<double>(*highest) - lo;
  for (float& h : heights) {
    // A flat sum (possible only on a tiny grid) has no highest node to scale: leave it at 0.
    h = range > 0 ? static_cast<float>((h - lo) / range * max_height) : 0.0f;
  }
}

}  // namespace

HeightField make_synthetic_terrain(const SyntheticTerrainSpec& spec) {
  validate(spec);
  const double cols = nodes_along(spec.x_max - spec.x_min, spec.cell_size);
  const double rows = nodes_along(spec.y_max - spec.y_min, spec.cell_size);
  require(rows * cols <= kMaxGridNodes, "cell_size",
          "a " + text(cols) + " x " + text(rows) + " grid (cell_size " + text(spec.cell_size) +
              ") exceeds the limit of 50 million nodes; use a larger cell_size");
  const double hills = spec.hills;
  require(rows * cols * hills <= kMaxHillTerms, "hills",
          text(hills) + " hills over a " + text(cols) + " x " + text(rows) + " grid are " +
              text(rows * cols * hills) +
              " hill-node terms, more than the limit of 2e+09; use fewer hills or a larger "
              "cell_size");
  require((rows + cols) * hills <= kMaxProfileNodes, "hills",
          text(hills) + " hills over a " + text(cols) + " x " + text(rows) + " grid need " +
              text((rows + cols) * hills) +
              " profile nodes, more than the limit of 2.5e+07; use fewer hills or a larger "
              "cell_size");
  const auto n_rows = static_cast<std::size_t>(rows), n_cols = static_cast<std::size_t>(cols);
  std::vector<float> heights = sum_of_hills(draw_hills(spec), spec, n_rows, n_cols);
  normalise(heights, spec.max_height);
  return HeightField(n_rows, n_cols, spec.cell_size, spec.x_min, spec.y_min, std::move(heights));
}

}  // namespace sprout
