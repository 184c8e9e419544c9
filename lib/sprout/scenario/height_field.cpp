#include "sprout/scenario/height_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace sprout {
namespace {

void require_grid_shape(std::size_t rows, std::size_t cols, std::size_t values) {
  if (rows < 2 || cols < 2) {
    throw std::invalid_argument("HeightField: a grid needs at least 2x2 nodes, got " +
                                std::to_string(rows) + "x" + std::to_string(cols));
  }
  // rows * cols could wrap around for absurd sizes; compare by division instead.
  if (rows > std::numeric_limits<std::size_t>::max() / cols || rows * cols != values) {
    throw std::invalid_argument("HeightField: " + std::to_string(rows) + "x" +
                                std::to_string(cols) + " grid given " + std::to_string(values) +
                                " heights");
  }
}

void require_placement(double cell_size, double origin_x, double origin_y) {
  if (!std::isfinite(cell_size) || cell_size <= 0) {
    throw std::invalid_argument("HeightField: cell size must be positive and finite, got " +
                                std::to_string(cell_size));
  }
  if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) {
    throw std::invalid_argument("HeightField: origin must be finite");
  }
}

// Below-ground and undefined heights read as ground level (cost-model §5). NaN fails `h > 0`.
float cleaned(float h) {
  return (std::isfinite(h) && h > 0.0f) ? h : 0.0f;
}

// Where a coordinate falls along one axis of the grid.
struct AxisPosition {
  std::size_t cell;  // index of the cell's lower node, 0..nodes-2
  double t;          // fraction within the cell, [0, 1]
  bool clamped;      // the coordinate lay outside the grid and was moved onto its edge
};

inline AxisPosition locate(double coord, double origin, double spacing, std::size_t nodes) {
  const double last = static_cast<double>(nodes - 1);
  double u = (coord - origin) / spacing;
  bool clamped = false;
  if (!(u >= 0.0)) {  // written this way so NaN also lands here, never as an index
    u = 0.0;
    clamped = true;
  } else if (u > last) {
    u = last;
    clamped = true;
  }
  // u >= 0, so truncation is floor. At the far edge (u == last) that would name a cell past the
  // grid: use the last cell with t = 1 instead.
  const std::size_t cell = std::min(static_cast<std::size_t>(u), nodes - 2);
  return {cell, u - static_cast<double>(cell), clamped};
}

inline double lerp(double a, double b, double t) {
  return a + t * (b - a);
}

}  // namespace

HeightField::HeightField(std::size_t rows, std::size_t cols, double cell_size, double origin_x,
                         double origin_y, std::vector<float> heights)
    : rows_(rows),
      cols_(cols),
      cell_(cell_size),
      x0_(origin_x),
      y0_(origin_y),
      heights_(std::move(heights)) {
  require_grid_shape(rows_, cols_, heights_.size());
  require_placement(cell_, x0_, y0_);
  std::transform(heights_.begin(), heights_.end(), heights_.begin(), cleaned);
  const auto [lowest, highest] = std::minmax_element(heights_.begin(), heights_.end());
  min_h_ = *lowest;
  max_h_ = *highest;
  block_rows_ = (rows_ - 2) / kBlock + 1;  // cells are 0..rows-2
  block_cols_ = (cols_ - 2) / kBlock + 1;
  block_max_.assign(block_rows_ * block_cols_, 0.0f);
  // A node on a block edge belongs to the cells on both sides of it: node i's blocks are those of
  // cells i - 1 and i, clipped to the grid's blocks. Worked out once per column and per row, not
  // per node: four integer divisions per node were most of a large DEM's set-up.
  auto first_block = [](std::size_t i, std::size_t blocks) {
    return i == 0 ? 0 : std::min((i - 1) / kBlock, blocks - 1);
  };
  auto last_block = [](std::size_t i, std::size_t blocks) {
    return std::min(i / kBlock, blocks - 1);
  };
  std::vector<std::size_t> bc_lo(cols_), bc_hi(cols_);
  for (std::size_t c = 0; c < cols_; ++c) {
    bc_lo[c] = first_block(c, block_cols_);
    bc_hi[c] = last_block(c, block_cols_);
  }
  for (std::size_t r = 0; r < rows_; ++r) {
    const std::size_t br_lo = first_block(r, block_rows_), br_hi = last_block(r, block_rows_);
    const float* row = heights_.data() + r * cols_;
    for (std::size_t br = br_lo; br <= br_hi; ++br) {
      float* maxima = block_max_.data() + br * block_cols_;
      for (std::size_t c = 0; c < cols_; ++c) {
        maxima[bc_lo[c]] = std::max(maxima[bc_lo[c]], row[c]);
        maxima[bc_hi[c]] = std::max(maxima[bc_hi[c]], row[c]);
      }
    }
  }
}

double HeightField::max_height_in(double x_lo, double x_hi, double y_lo, double y_hi) const {
  const std::size_t c0 = locate(x_lo, x0_, cell_, cols_).cell / kBlock;
  const std::size_t c1 = locate(x_hi, x0_, cell_, cols_).cell / kBlock;
  const std::size_t r0 = locate(y_lo, y0_, cell_, rows_).cell / kBlock;
  const std::size_t r1 = locate(y_hi, y0_, cell_, rows_).cell / kBlock;
  float m = 0.0f;
  for (std::size_t br = r0; br <= r1; ++br) {
    for (std::size_t bc = c0; bc <= c1; ++bc) m = std::max(m, block_max_[br * block_cols_ + bc]);
  }
  return m;
}

double HeightField::height(double x, double y) const {
  const AxisPosition px = locate(x, x0_, cell_, cols_);
  const AxisPosition py = locate(y, y0_, cell_, rows_);
  const float* south = heights_.data() + py.cell * cols_ + px.cell;  // row of smaller y
  const float* north = south + cols_;
  return lerp(lerp(south[0], south[1], px.t), lerp(north[0], north[1], px.t), py.t);
}

double HeightField::height(double x, double y, double& dh_dx, double& dh_dy) const {
  const AxisPosition px = locate(x, x0_, cell_, cols_);
  const AxisPosition py = locate(y, y0_, cell_, rows_);
  const float* south = heights_.data() + py.cell * cols_ + px.cell;
  const float* north = south + cols_;
  // Widen before subtracting: a float difference would round.
  const double sw = south[0], se = south[1], nw = north[0], ne = north[1];
  const double along_south = lerp(sw, se, px.t);
  const double along_north = lerp(nw, ne, px.t);
  // Outside the grid the clamped interpolant does not change with that coordinate at all.
  dh_dx = px.clamped ? 0.0 : lerp(se - sw, ne - nw, py.t) / cell_;
  dh_dy = py.clamped ? 0.0 : (along_north - along_south) / cell_;
  return lerp(along_south, along_north, py.t);
}

}  // namespace sprout
