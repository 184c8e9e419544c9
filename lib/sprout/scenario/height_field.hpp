#pragma once
// A terrain height field: a regular grid of heights, read bilinearly (cost-model §5).
#include <cstddef>
#include <vector>

namespace sprout {

// Heights H[r][c] on a regular grid; node (r, c) stands at (origin_x + c*cell, origin_y + r*cell).
// Row 0 is the row of smallest y. Heights are stored already cleaned: below 0 and no-data read as
// 0.
class HeightField {
 public:
  // heights: row-major, rows*cols values, row 0 first. Throws std::invalid_argument on bad sizes,
  // a non-positive or non-finite cell size, or a grid smaller than 2x2.
  HeightField(std::size_t rows, std::size_t cols, double cell_size, double origin_x,
              double origin_y, std::vector<float> heights);

  // Bilinear interpolation; outside the grid the position is clamped to the grid's edge.
  double height(double x, double y) const;
  // The same, and the partial derivatives dh/dx, dh/dy of the interpolant (0 across a clamped
  // direction). Inside one cell the interpolant is smooth; across cell edges it is continuous.
  double height(double x, double y, double& dh_dx, double& dh_dy) const;

  std::size_t rows() const { return rows_; }
  std::size_t cols() const { return cols_; }
  double cell_size() const { return cell_; }
  double origin_x() const { return x0_; }
  double origin_y() const { return y0_; }
  double max_x() const { return x0_ + cell_ * static_cast<double>(cols_ - 1); }
  double max_y() const { return y0_ + cell_ * static_cast<double>(rows_ - 1); }
  double min_height() const { return min_h_; }
  double max_height() const { return max_h_; }
  // An upper bound of the terrain over the rectangle [x_lo, x_hi] x [y_lo, y_hi]: the highest node
  // of the blocks of cells it touches (a bilinear cell never rises above its corners). Cheap:
  // lets a path evaluation skip segments that fly far above the ground.
  double max_height_in(double x_lo, double x_hi, double y_lo, double y_hi) const;
  // Height of grid node (r, c) as stored.
  double at(std::size_t r, std::size_t c) const { return heights_[r * cols_ + c]; }

  // max_height_in reads the highest node of each block of kBlock x kBlock cells (nodes on the
  // block's edges included).
  static constexpr std::size_t kBlock = 8;

 private:
  std::size_t rows_, cols_;
  double cell_, x0_, y0_;
  std::vector<float> heights_;
  double min_h_ = 0, max_h_ = 0;
  std::size_t block_rows_ = 0, block_cols_ = 0;
  std::vector<float> block_max_;
};

}  // namespace sprout
