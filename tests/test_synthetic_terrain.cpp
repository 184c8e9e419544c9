// make_synthetic_terrain: reproducible from its seed, normalised, smooth, and checked.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "sprout/base/input_error.hpp"
#include "sprout/scenario/terrain_sources.hpp"

namespace {

using sprout::HeightField;
using sprout::SyntheticTerrainSpec;

bool same_grid(const HeightField& a, const HeightField& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (std::size_t r = 0; r < a.rows(); ++r) {
    for (std::size_t c = 0; c < a.cols(); ++c) {
      if (a.at(r, c) != b.at(r, c)) return false;
    }
  }
  return true;
}

double largest_step_between_neighbours(const HeightField& f) {
  double largest = 0;
  for (std::size_t r = 0; r < f.rows(); ++r) {
    for (std::size_t c = 0; c < f.cols(); ++c) {
      if (c + 1 < f.cols()) largest = std::max(largest, std::fabs(f.at(r, c + 1) - f.at(r, c)));
      if (r + 1 < f.rows()) largest = std::max(largest, std::fabs(f.at(r + 1, c) - f.at(r, c)));
    }
  }
  return largest;
}

// The field an invalid spec is refused with.
std::string refused_field(const SyntheticTerrainSpec& spec) {
  try {
    sprout::make_synthetic_terrain(spec);
  } catch (const sprout::InputError& e) {
    return e.field();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("synthetic terrain: the same seed gives the same grid") {
  SyntheticTerrainSpec spec;
  spec.seed = 12345;
  CHECK(same_grid(sprout::make_synthetic_terrain(spec), sprout::make_synthetic_terrain(spec)));
}

TEST_CASE("synthetic terrain: different seeds give different grids") {
  SyntheticTerrainSpec a, b;
  a.seed = 1;
  b.seed = 2;
  CHECK_FALSE(same_grid(sprout::make_synthetic_terrain(a), sprout::make_synthetic_terrain(b)));
  b.seed = std::numeric_limits<std::uint64_t>::max();
  CHECK_FALSE(same_grid(sprout::make_synthetic_terrain(a), sprout::make_synthetic_terrain(b)));
}

TEST_CASE("synthetic terrain: lowest node is 0 and highest is exactly max_height") {
  for (const double max_height : {250.0, 123.5, 1.0}) {
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      SyntheticTerrainSpec spec;
      spec.seed = seed;
      spec.max_height = max_height;
      const HeightField f = sprout::make_synthetic_terrain(spec);
      CAPTURE(seed);
      CAPTURE(max_height);
      CHECK(f.min_height() == 0.0);
      CHECK(f.max_height() == max_height);
    }
  }
  SyntheticTerrainSpec flat;
  flat.max_height = 0;
  const HeightField f = sprout::make_synthetic_terrain(flat);
  CHECK(f.min_height() == 0.0);
  CHECK(f.max_height() == 0.0);
}

TEST_CASE("synthetic terrain: the grid covers the box, edges included") {
  SUBCASE("the default box, 1045 x 879 m at 5 m") {
    const HeightField f = sprout::make_synthetic_terrain(SyntheticTerrainSpec{});
    CHECK(f.cols() == 210);  // 1045 / 5 = 209 cells exactly
    CHECK(f.rows() == 177);  // 879 / 5 = 175.8 cells, rounded up
    CHECK(f.origin_x() == 0.0);
    CHECK(f.origin_y() == 0.0);
    CHECK(f.max_x() == 1045.0);
    CHECK(f.max_y() == 880.0);
  }
  SUBCASE("an offset box whose extent is a whole number of cells but for rounding") {
    SyntheticTerrainSpec spec;
    spec.x_min = -100;
    spec.x_max = -79;  // 21 / 0.7 is 30.000000000000004 in doubles
    spec.y_min = 40;
    spec.y_max = 47;
    spec.cell_size = 0.7;
    const HeightField f = sprout::make_synthetic_terrain(spec);
    CHECK(f.cols() == 31);
    CHECK(f.rows() == 11);
    CHECK(f.origin_x() == -100.0);
    CHECK(f.origin_y() == 40.0);
    CHECK(f.max_x() >= spec.x_max - 1e-9);
    CHECK(f.max_y() >= spec.y_max - 1e-9);
  }
}

TEST_CASE("synthetic terrain: neighbouring nodes differ little (the hills are smooth)") {
  // Hills are at least 5 % of the box's smaller side wide (44 m here, ~9 cells); over 200 seeds
  // the largest step between neighbours was 5.3 % of max_height when this was written.
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    SyntheticTerrainSpec spec;
    spec.seed = seed;
    const HeightField f = sprout::make_synthetic_terrain(spec);
    CAPTURE(seed);
    CHECK(largest_step_between_neighbours(f) <= 0.1 * spec.max_height);
  }
}

TEST_CASE("synthetic terrain: invalid specs are refused naming the field") {
  SyntheticTerrainSpec spec;
  SUBCASE("cell size") {
    spec.cell_size = 0;
    CHECK(refused_field(spec) == "terrain.cell_size");
    spec.cell_size = -5;
    CHECK(refused_field(spec) == "terrain.cell_size");
    spec.cell_size = std::numeric_limits<double>::quiet_NaN();
    CHECK(refused_field(spec) == "terrain.cell_size");
  }
  SUBCASE("hills") {
    spec.hills = 0;
    CHECK(refused_field(spec) == "terrain.hills");
  }
  SUBCASE("max height") {
    spec.max_height = -1;
    CHECK(refused_field(spec) == "terrain.max_height");
    spec.max_height = std::numeric_limits<double>::infinity();
    CHECK(refused_field(spec) == "terrain.max_height");
  }
  SUBCASE("box") {
    spec.x_max = spec.x_min;
    CHECK(refused_field(spec) == "terrain.x_max");
    spec = SyntheticTerrainSpec{};
    spec.y_max = spec.y_min - 1;
    CHECK(refused_field(spec) == "terrain.y_max");
  }
  SUBCASE("a grid too large to hold, named with its limit") {
    spec.cell_size = 0.01;  // 104501 x 87901 nodes
    CHECK_THROWS_WITH_AS(sprout::make_synthetic_terrain(spec), doctest::Contains("50 million"),
                         sprout::InputError);
  }
  SUBCASE("a small valid spec is accepted") {
    spec.x_max = 10;
    spec.y_max = 10;
    spec.cell_size = 5;
    spec.hills = 1;
    CHECK(refused_field(spec) == "(accepted)");
  }
}
