#pragma once
// The constraint Jacobian in x (the interior control points) in sparse triplet form, for Ipopt,
// whose sparsity pattern must be fixed before the first evaluation. Constraint c touches the
// waypoints [first, first + count) and waypoint i depends on the control points
// first_column(i) .. first_column(i) + degree, so row c is non-zero only over one contiguous run
// of interior control points (x, y and z of each). No Ipopt header here: the tests use it.
#include <cstddef>
#include <vector>

#include "sprout/objective/path_constraints.hpp"
#include "sprout/path/bspline.hpp"

namespace sprout::ipopt {

class SparseConstraintJacobian {
 public:
  // Row r of the matrix is constraint rows[r] of `constraints`. Keeps a reference to basis: it
  // must outlive this object.
  SparseConstraintJacobian(const PathConstraints& constraints, const BSplineBasis& basis,
                           const std::vector<std::size_t>& rows);

  std::size_t rows() const { return rows_.size(); }
  std::size_t nonzeros() const { return row_index_.size(); }
  // The row (position in `rows`) and column (index into x) of every non-zero, in the order of
  // values().
  const std::vector<int>& row_indices() const { return row_index_; }
  const std::vector<int>& column_indices() const { return column_index_; }

  // The chain rule dg/dx = dg/dW * dW/dx, row by row: `blocks` is the gradient buffer of
  // PathConstraints::evaluate; `values` receives nonzeros() doubles (overwritten).
  void values(const double* blocks, double* values) const;

 private:
  struct Row {
    std::size_t first_waypoint, waypoint_count;
    std::size_t block_offset;   // into the PathConstraints gradient buffer
    std::size_t first_control;  // the first interior control point (1 .. M-2) of the run
    std::size_t value_offset;   // into values: 3 doubles per control point of the run
    std::size_t controls;       // length of the run
  };
  const BSplineBasis& basis_;
  std::vector<Row> rows_;
  std::vector<int> row_index_, column_index_;
};

}  // namespace sprout::ipopt
