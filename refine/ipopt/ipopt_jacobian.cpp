#include "ipopt/ipopt_jacobian.hpp"

#include <algorithm>

namespace sprout::ipopt {

SparseConstraintJacobian::SparseConstraintJacobian(const PathConstraints& constraints,
                                                   const BSplineBasis& basis,
                                                   const std::vector<std::size_t>& rows)
    : basis_(basis) {
  const std::size_t m = basis.control_points();
  const std::size_t degree = static_cast<std::size_t>(basis.degree());
  rows_.reserve(rows.size());
  std::size_t offset = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::size_t c = rows[r];
    const ConstraintInfo& k = constraints.info()[c];
    Row row{k.first_waypoint, k.waypoint_count, constraints.jacobian_offset(c), 1, offset, 0};
    if (k.waypoint_count > 0) {
      // first_column grows with the waypoint, so the run spans from the first waypoint's first
      // column to the last waypoint's last; the pinned ends (0 and M-1) are not variables.
      const std::size_t lo = std::max<std::size_t>(1, basis.first_column(k.first_waypoint));
      const std::size_t hi =
          std::min(m - 2, basis.first_column(k.first_waypoint + k.waypoint_count - 1) + degree);
      if (lo <= hi) {
        row.first_control = lo;
        row.controls = hi - lo + 1;
      }
    }
    for (std::size_t j = 0; j < 3 * row.controls; ++j) {
      row_index_.push_back(static_cast<int>(r));
      column_index_.push_back(static_cast<int>(3 * (row.first_control - 1) + j));
    }
    offset += 3 * row.controls;
    rows_.push_back(row);
  }
}

void SparseConstraintJacobian::values(const double* blocks, double* values) const {
  const std::size_t m = basis_.control_points();
  const std::size_t span = static_cast<std::size_t>(basis_.degree()) + 1;
  std::fill(values, values + nonzeros(), 0.0);
  for (const Row& row : rows_) {
    if (row.controls == 0) continue;
    const double* block = blocks + row.block_offset;
    double* out = values + row.value_offset;
    for (std::size_t q = 0; q < row.waypoint_count; ++q) {
      const std::size_t i = row.first_waypoint + q;  // waypoint i = sum_s w_s C[first + s]
      const std::size_t first = basis_.first_column(i);
      const double* weights = basis_.weights(i);
      for (std::size_t s = 0; s < span; ++s) {
        const std::size_t col = first + s;
        if (col == 0 || col + 1 >= m || weights[s] == 0) continue;  // pinned, or past the end
        double* slot = out + 3 * (col - row.first_control);
        for (std::size_t a = 0; a < 3; ++a) slot[a] += weights[s] * block[3 * q + a];
      }
    }
  }
}

}  // namespace sprout::ipopt
