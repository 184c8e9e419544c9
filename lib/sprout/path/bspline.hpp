#pragma once
// Clamped uniform B-splines: the parametrization the refiners optimise (control points -> N
// waypoints) and the smoothing step of MSPGPP (paper §III-D).
#include <cstddef>
#include <vector>

#include "sprout/base/types.hpp"

namespace sprout {

// The fixed linear map from M control points to N samples of a clamped uniform B-spline of degree
// p, sampled at u_i = i/(N-1), i = 0..N-1, on the knot vector with p+1 repeated knots at each end
// and uniform interior knots. Sample 0 equals control point 0 and sample N-1 equals control point
// M-1 (clamping). Each row holds at most p+1 non-zero weights, summing to 1.
class BSplineBasis {
 public:
  // Throws std::invalid_argument unless degree >= 1, control_points >= degree + 1, samples >= 2.
  BSplineBasis(std::size_t control_points, int degree, std::size_t samples);

  std::size_t control_points() const { return m_; }
  std::size_t samples() const { return n_; }
  int degree() const { return p_; }

  // Samples of the curve: N waypoints from M control points. Throws std::invalid_argument unless
  // control.size() == M.
  Waypoints evaluate(const Waypoints& control) const;
  // Chain rule back through the map: adds B^T * d_samples into d_control (size M, not cleared).
  // Allocates nothing. Throws std::invalid_argument unless the sizes are N and M.
  void add_transpose(const Waypoints& d_samples, Waypoints& d_control) const;
  // Row i: the first non-zero column and the (p+1) weights from there (weights past M-1 are 0).
  std::size_t first_column(std::size_t i) const { return first_[i]; }
  const double* weights(std::size_t i) const { return &w_[i * static_cast<std::size_t>(p_ + 1)]; }
  // Dense N x M matrix, for tests and small problems.
  Eigen::MatrixXd dense() const;

 private:
  std::size_t m_, n_;
  int p_;
  std::vector<std::size_t> first_;
  std::vector<double> w_;
};

// One point of a clamped uniform B-spline of the given degree at u in [0, 1] (de Boor). Throws
// std::invalid_argument on the BSplineBasis conditions or u outside [0, 1] (or NaN).
Vec3 bspline_point(const Waypoints& control, int degree, double u);

// Resample a polyline (n >= 2 points) to `count` points equally spaced by arc length; the first and
// last points are kept exactly. Zero-length polylines give `count` copies of the point; repeated
// points (zero-length segments) are allowed. Throws std::invalid_argument if n < 2 or count < 2.
Waypoints resample_by_arc_length(const Waypoints& polyline, std::size_t count);

// Least-squares fit of M control points of a clamped uniform B-spline of degree p to a polyline:
// the polyline is resampled by arc length to `fit_samples` points, matched to the curve at
// u_i = i/(fit_samples-1); the first and last control points are pinned to the polyline's ends.
// Throws std::invalid_argument on the BSplineBasis conditions, fewer than 2 polyline points, or
// fit_samples < control_points (and if the samples still fail to determine the control points).
Waypoints fit_control_points(const Waypoints& polyline, std::size_t control_points, int degree,
                             std::size_t fit_samples = 200);

// Least-squares fit of M control points to N samples taken as the curve's own samples, at
// u_i = i/(N-1) as BSplineBasis(M, p, N) samples it: the ends pinned, nothing resampled. With
// M = N the spline interpolates them, so the fit of a sampled spline's own waypoints with as many
// control points as the spline had gives that spline back. Throws std::invalid_argument on the
// BSplineBasis conditions or when N < M.
Waypoints fit_to_samples(const Waypoints& samples, std::size_t control_points, int degree);

// The paper's eq. 29 as printed: a Bezier curve of degree n = control.size()-1 through the
// Bernstein polynomials, sampled at u = 0, 1/(count-1), ..., 1 (evaluated by de Casteljau, which is
// stable at high degree where binomial coefficients overflow). Throws std::invalid_argument if
// control is empty or count < 2.
Waypoints bezier_smooth(const Waypoints& control, std::size_t count);

}  // namespace sprout
