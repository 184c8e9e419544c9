// HeightField: bilinear reading, clamping at the edge, gradients, cleaning (cost-model §5).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sprout/scenario/height_field.hpp"
#include "sprout/scenario/terrain_sources.hpp"

namespace {

using sprout::HeightField;

// A bumpy, non-planar 4 x 5 grid (rows x cols), so that a mix-up of rows and columns or a wrong
// interpolation weight shows.
HeightField bumpy_field() {
  const std::size_t rows = 4, cols = 5;
  std::vector<float> h(rows * cols);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      h[r * cols + c] = static_cast<float>(50 + 20 * std::sin(1.3 * c + 0.4) * std::cos(0.9 * r) +
                                           3.0 * static_cast<double>(r * c));
    }
  }
  return HeightField(rows, cols, 2.5, 10.0, -5.0, std::move(h));
}

// Heights of the plane a + b x + c y at the nodes. Every value here is a multiple of 1/64, exact
// in a float, so the stored grid is the plane itself.
HeightField plane_field(double a, double b, double c) {
  const std::size_t rows = 6, cols = 7;
  const double cell = 0.5, x0 = -1.0, y0 = 2.0;
  std::vector<float> h(rows * cols);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t col = 0; col < cols; ++col) {
      const double x = x0 + cell * static_cast<double>(col), y = y0 + cell * static_cast<double>(r);
      h[r * cols + col] = static_cast<float>(a + b * x + c * y);
    }
  }
  return HeightField(rows, cols, cell, x0, y0, std::move(h));
}

double node_x(const HeightField& f, std::size_t c) {
  return f.origin_x() + f.cell_size() * static_cast<double>(c);
}
double node_y(const HeightField& f, std::size_t r) {
  return f.origin_y() + f.cell_size() * static_cast<double>(r);
}

}  // namespace

TEST_CASE("height field: bilinear interpolation is exact at the grid nodes") {
  const HeightField f = bumpy_field();
  CHECK(f.rows() == 4);
  CHECK(f.cols() == 5);
  CHECK(f.max_x() == 20.0);
  CHECK(f.max_y() == 2.5);
  for (std::size_t r = 0; r < f.rows(); ++r) {
    for (std::size_t c = 0; c < f.cols(); ++c) {
      CAPTURE(r);
      CAPTURE(c);
      CHECK(f.height(node_x(f, c), node_y(f, r)) == f.at(r, c));
      double gx = 0, gy = 0;
      CHECK(f.height(node_x(f, c), node_y(f, r), gx, gy) == f.at(r, c));
    }
  }
}

TEST_CASE("height field: bilinear interpolation reproduces a plane exactly") {
  const double a = 50, b = 1.5, c = -0.75;
  const HeightField f = plane_field(a, b, c);
  // Points on a lattice that does not line up with the grid, edges included.
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 40; ++j) {
      const double x = f.origin_x() + (f.max_x() - f.origin_x()) * i / 40.0;
      const double y = f.origin_y() + (f.max_y() - f.origin_y()) * j / 40.0;
      CAPTURE(x);
      CAPTURE(y);
      double gx = 0, gy = 0;
      const double h = f.height(x, y, gx, gy);
      CHECK(h == doctest::Approx(a + b * x + c * y).epsilon(1e-13));
      CHECK(f.height(x, y) == h);
      CHECK(gx == doctest::Approx(b).epsilon(1e-12));
      CHECK(gy == doctest::Approx(c).epsilon(1e-12));
    }
  }
}

TEST_CASE("height field: positions outside the grid clamp to its edge") {
  const HeightField f = bumpy_field();
  const double x_mid = 13.7, y_mid = -3.1;  // inside
  CHECK(f.height(-1e6, y_mid) == f.height(f.origin_x(), y_mid));
  CHECK(f.height(1e6, y_mid) == f.height(f.max_x(), y_mid));
  CHECK(f.height(x_mid, -1e6) == f.height(x_mid, f.origin_y()));
  CHECK(f.height(x_mid, 1e6) == f.height(x_mid, f.max_y()));
  CHECK(f.height(-50, -50) == f.at(0, 0));
  CHECK(f.height(1e9, 1e9) == f.at(f.rows() - 1, f.cols() - 1));
  CHECK(f.height(-1e9, 1e9) == f.at(f.rows() - 1, 0));
  CHECK(f.height(1e9, -1e9) == f.at(0, f.cols() - 1));
  // The very edge reads the last cell, not past it.
  CHECK(f.height(f.max_x(), f.max_y()) == f.at(f.rows() - 1, f.cols() - 1));
  // A NaN position must not become an index: it is clamped like any other.
  CHECK(std::isfinite(f.height(std::numeric_limits<double>::quiet_NaN(), y_mid)));
}

TEST_CASE("height field: gradient matches central finite differences inside cells") {
  const HeightField f = bumpy_field();
  const double step = 1e-6 * f.cell_size();
  for (std::size_t r = 0; r + 1 < f.rows(); ++r) {
    for (std::size_t c = 0; c + 1 < f.cols(); ++c) {
      for (const double tx : {0.1, 0.37, 0.5, 0.83}) {
        for (const double ty : {0.15, 0.6, 0.9}) {
          const double x = node_x(f, c) + tx * f.cell_size();
          const double y = node_y(f, r) + ty * f.cell_size();
          double gx = 0, gy = 0;
          f.height(x, y, gx, gy);
          const double fd_x = (f.height(x + step, y) - f.height(x - step, y)) / (2 * step);
          const double fd_y = (f.height(x, y + step) - f.height(x, y - step)) / (2 * step);
          CAPTURE(x);
          CAPTURE(y);
          // Relative to the slope, or to 1 m/m where the slope is nearly flat.
          CHECK(std::fabs(gx - fd_x) <= 1e-6 * std::max(1.0, std::fabs(fd_x)));
          CHECK(std::fabs(gy - fd_y) <= 1e-6 * std::max(1.0, std::fabs(fd_y)));
        }
      }
    }
  }
}

TEST_CASE("height field: gradient is zero along a clamped direction") {
  const HeightField f = bumpy_field();
  const double y = -3.1;
  double gx_edge = 0, gy_edge = 0, gx = 0, gy = 0;
  f.height(f.origin_x(), y, gx_edge, gy_edge);
  SUBCASE("west of the grid: dh/dx is 0, dh/dy is that of the west edge") {
    f.height(f.origin_x() - 7.0, y, gx, gy);
    CHECK(gx == 0.0);
    CHECK(gy == doctest::Approx(gy_edge));
    CHECK(gy != 0.0);
  }
  SUBCASE("north of the grid: dh/dy is 0") {
    f.height(13.7, f.max_y() + 1.0, gx, gy);
    CHECK(gy == 0.0);
    CHECK(gx != 0.0);
  }
  SUBCASE("beyond a corner: both are 0") {
    f.height(f.max_x() + 1.0, f.origin_y() - 1.0, gx, gy);
    CHECK(gx == 0.0);
    CHECK(gy == 0.0);
  }
  SUBCASE("exactly on the far edge: the last cell's slope, not 0") {
    f.height(f.max_x(), y, gx, gy);
    const double x_inside = f.max_x() - 0.01 * f.cell_size();
    double gx_inside = 0, gy_inside = 0;
    f.height(x_inside, y, gx_inside, gy_inside);
    CHECK(gx == doctest::Approx(gx_inside));
    CHECK(gx != 0.0);
  }
}

TEST_CASE("height field: constructor cleans negative and NaN heights and finds min and max") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const HeightField f(2, 3, 1.0, 0.0, 0.0, {-5.0f, 7.5f, nan, 2.0f, -inf, 12.25f});
  CHECK(f.at(0, 0) == 0.0);
  CHECK(f.at(0, 1) == 7.5);
  CHECK(f.at(0, 2) == 0.0);
  CHECK(f.at(1, 0) == 2.0);
  CHECK(f.at(1, 1) == 0.0);
  CHECK(f.at(1, 2) == 12.25);
  CHECK(f.min_height() == 0.0);
  CHECK(f.max_height() == 12.25);
  // Row 1 is the row at larger y.
  CHECK(f.height(0.0, 1.0) == 2.0);
  const HeightField high(2, 2, 1.0, 0.0, 0.0, {3.0f, 4.0f, 5.0f, 6.0f});
  CHECK(high.min_height() == 3.0);
  CHECK(high.max_height() == 6.0);
}

TEST_CASE("height field: constructor rejects bad sizes and cell sizes") {
  const std::vector<float> four(4, 1.0f);
  CHECK_THROWS_AS(HeightField(1, 4, 1.0, 0, 0, four), std::invalid_argument);
  CHECK_THROWS_AS(HeightField(4, 1, 1.0, 0, 0, four), std::invalid_argument);
  CHECK_THROWS_AS(HeightField(2, 3, 1.0, 0, 0, four), std::invalid_argument);
  CHECK_THROWS_AS(HeightField(2, 2, 0.0, 0, 0, four), std::invalid_argument);
  CHECK_THROWS_AS(HeightField(2, 2, -1.0, 0, 0, four), std::invalid_argument);
  CHECK_THROWS_AS(HeightField(2, 2, std::numeric_limits<double>::quiet_NaN(), 0, 0, four),
                  std::invalid_argument);
  CHECK_THROWS_AS(HeightField(2, 2, std::numeric_limits<double>::infinity(), 0, 0, four),
                  std::invalid_argument);
  // (2^(digits-2) + 1) * 4 wraps around to 4 in std::size_t; the size check must not be fooled.
  const std::size_t huge = (std::size_t{1} << (std::numeric_limits<std::size_t>::digits - 2)) + 1;
  CHECK_THROWS_AS(HeightField(huge, 4, 1.0, 0, 0, four), std::invalid_argument);
  CHECK_NOTHROW(HeightField(2, 2, 1.0, 0, 0, four));
}

TEST_CASE("height field: max_height_in bounds the interpolant over any rectangle") {
  sprout::SyntheticTerrainSpec spec;
  spec.x_max = 400;
  spec.y_max = 300;
  spec.cell_size = 3;
  spec.seed = 11;
  const sprout::HeightField f = sprout::make_synthetic_terrain(spec);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-20, 420), uy(-20, 320), u01(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    double x0 = ux(rng), x1 = ux(rng), y0 = uy(rng), y1 = uy(rng);
    if (x1 < x0) std::swap(x0, x1);
    if (y1 < y0) std::swap(y0, y1);
    const double bound = f.max_height_in(x0, x1, y0, y1);
    double highest = 0;
    for (int k = 0; k < 200; ++k) {
      highest = std::max(highest, f.height(x0 + u01(rng) * (x1 - x0), y0 + u01(rng) * (y1 - y0)));
    }
    highest = std::max({highest, f.height(x0, y0), f.height(x1, y1)});
    CAPTURE(trial);
    CHECK(bound >= highest);
    CHECK(bound <= f.max_height());
  }
}

TEST_CASE("height field: a point's block maximum is the highest node of its block's cells") {
  // Grids whose sides do and do not fill whole blocks (HeightField::kBlock cells a side), and
  // the smallest one: the maximum max_height_in gives for a point is that of every node of every
  // cell in the point's block, nodes on the block's edges included, and of no other node.
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> uh(-5, 100);
  const std::size_t block = sprout::HeightField::kBlock;
  // Not a structured binding: doctest's CAPTURE takes its names into a lambda, which clang refuses
  // for a binding.
  for (const auto& shape :
       {std::pair<std::size_t, std::size_t>{2, 2}, {9, 9}, {17, 10}, {20, 33}, {2, 40}}) {
    const std::size_t rows = shape.first, cols = shape.second;
    CAPTURE(rows);
    CAPTURE(cols);
    std::vector<float> heights(rows * cols);
    for (float& h : heights) h = uh(rng);
    const sprout::HeightField f(rows, cols, 2.0, 10, 20, heights);
    for (std::size_t r = 0; r + 1 < rows; ++r) {
      for (std::size_t c = 0; c + 1 < cols; ++c) {
        // The middle of cell (r, c), and the highest node of the cells of its block.
        const double x = 10 + 2.0 * (static_cast<double>(c) + 0.5);
        const double y = 20 + 2.0 * (static_cast<double>(r) + 0.5);
        const std::size_t r0 = r / block * block, c0 = c / block * block;
        float highest = 0;
        for (std::size_t i = r0; i <= std::min(r0 + block, rows - 1); ++i) {
          for (std::size_t j = c0; j <= std::min(c0 + block, cols - 1); ++j) {
            highest = std::max(highest, std::max(heights[i * cols + j], 0.0f));
          }
        }
        CAPTURE(r);
        CAPTURE(c);
        CHECK(f.max_height_in(x, x, y, y) == highest);
      }
    }
  }
}
