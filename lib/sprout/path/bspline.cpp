#include "sprout/path/bspline.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sprout {

namespace {

// The clamped uniform knot vector t_0..t_{M+p} of M control points and degree p: p+1 zeros,
// M-p-1 interior knots at j/(M-p), p+1 ones. It is computed on demand rather than stored so that
// the basis constructor, de Boor and the tests all see the very same double for every knot.
class ClampedUniformKnots {
 public:
  ClampedUniformKnots(std::size_t control_points, std::size_t degree)
      : m_(control_points), p_(degree) {}

  double operator[](std::size_t index) const {
    if (index <= p_) return 0.0;
    if (index >= m_) return 1.0;
    return static_cast<double>(index - p_) / static_cast<double>(m_ - p_);
  }

  // The span k in [p, M-1] with t_k <= u < t_{k+1}; u = 1 belongs to the last span, k = M-1, so
  // the right end is evaluated by the last polynomial piece instead of falling off the knots.
  std::size_t span(double u) const {
    const std::size_t last = m_ - 1;
    if (u >= 1.0) return last;
    if (u <= 0.0) return p_;
    const double spans = static_cast<double>(m_ - p_);
    std::size_t k = p_ + static_cast<std::size_t>(std::floor(u * spans));
    k = std::clamp(k, p_, last);
    // The multiplication above may round across a knot; settle against the knots themselves.
    while (k > p_ && u < (*this)[k]) --k;
    while (k < last && u >= (*this)[k + 1]) ++k;
    return k;
  }

 private:
  std::size_t m_, p_;
};

// The parameter of sample i of n: u = i/(n-1), exactly 0 and 1 at the ends.
double sample_parameter(std::size_t i, std::size_t n) {
  return static_cast<double>(i) / static_cast<double>(n - 1);
}

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

void require_valid_spline(std::size_t control_points, int degree, const char* caller) {
  require(degree >= 1, std::string(caller) + ": degree must be at least 1");
  require(control_points >= static_cast<std::size_t>(degree) + 1,
          std::string(caller) + ": need at least degree + 1 control points");
}

// The p+1 basis functions N_{k-p..k, p}(u) that are non-zero on span k, by the Cox-de Boor
// recursion run upwards from degree 0: each degree splits every function of the degree below
// between its two neighbours. `left`/`right` are scratch of size p+1 (u minus the knots behind,
// the knots ahead minus u), passed in so that a caller with many samples allocates them once.
void nonzero_basis(const ClampedUniformKnots& knots, std::size_t degree, std::size_t span, double u,
                   double* basis, double* left, double* right) {
  basis[0] = 1.0;
  for (std::size_t d = 1; d <= degree; ++d) {
    left[d] = u - knots[span + 1 - d];
    right[d] = knots[span + d] - u;
    double carried = 0.0;
    for (std::size_t r = 0; r < d; ++r) {
      // The denominator is the width of a knot interval that contains the span, so it is > 0.
      const double share = basis[r] / (right[r + 1] + left[d - r]);
      basis[r] = carried + right[r + 1] * share;
      carried = left[d - r] * share;
    }
    basis[d] = carried;
  }
}

// Cumulative arc length at every vertex of the polyline (0 at the first).
std::vector<double> cumulative_lengths(const Waypoints& polyline) {
  std::vector<double> length(polyline.size(), 0.0);
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    length[i] = length[i - 1] + (polyline[i] - polyline[i - 1]).norm();
  }
  return length;
}

}  // namespace

BSplineBasis::BSplineBasis(std::size_t control_points, int degree, std::size_t samples)
    : m_(control_points), n_(samples), p_(degree) {
  require_valid_spline(control_points, degree, "BSplineBasis");
  require(samples >= 2, "BSplineBasis: need at least 2 samples");

  const std::size_t p = static_cast<std::size_t>(degree);
  const std::size_t row_width = p + 1;
  const ClampedUniformKnots knots(m_, p);
  first_.resize(n_);
  // Zero-filled: with clamped knots span k <= M-1, so no weight ever lands past column M-1, but
  // the contract promises zeros there, and zero-filling keeps that true without a special case.
  w_.assign(n_ * row_width, 0.0);
  std::vector<double> left(row_width), right(row_width);
  for (std::size_t i = 0; i < n_; ++i) {
    const double u = sample_parameter(i, n_);
    const std::size_t span = knots.span(u);
    first_[i] = span - p;
    nonzero_basis(knots, p, span, u, &w_[i * row_width], left.data(), right.data());
  }
  // Clamping, exactly: the recurrence can leave an end weight at 1 - 1e-16, and a path must start
  // and end on its pinned control points to the bit.
  std::fill(w_.begin(), w_.begin() + static_cast<std::ptrdiff_t>(row_width), 0.0);
  w_[0] = 1.0;
  first_[0] = 0;
  std::fill(w_.end() - static_cast<std::ptrdiff_t>(row_width), w_.end(), 0.0);
  w_.back() = 1.0;
  first_[n_ - 1] = m_ - row_width;
}

Waypoints BSplineBasis::evaluate(const Waypoints& control) const {
  require(control.size() == m_, "BSplineBasis::evaluate: control point count mismatch");
  const std::size_t row_width = static_cast<std::size_t>(p_) + 1;
  Waypoints samples(n_, Vec3::Zero());
  for (std::size_t i = 0; i < n_; ++i) {
    const double* w = weights(i);
    const Vec3* column = &control[first_[i]];
    for (std::size_t j = 0; j < row_width; ++j) samples[i] += w[j] * column[j];
  }
  return samples;
}

void BSplineBasis::add_transpose(const Waypoints& d_samples, Waypoints& d_control) const {
  require(d_samples.size() == n_, "BSplineBasis::add_transpose: sample gradient size mismatch");
  require(d_control.size() == m_, "BSplineBasis::add_transpose: control gradient size mismatch");
  const std::size_t row_width = static_cast<std::size_t>(p_) + 1;
  for (std::size_t i = 0; i < n_; ++i) {
    const double* w = weights(i);
    Vec3* column = &d_control[first_[i]];
    for (std::size_t j = 0; j < row_width; ++j) column[j] += w[j] * d_samples[i];
  }
}

Eigen::MatrixXd BSplineBasis::dense() const {
  const std::size_t row_width = static_cast<std::size_t>(p_) + 1;
  Eigen::MatrixXd matrix =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n_), static_cast<Eigen::Index>(m_));
  for (std::size_t i = 0; i < n_; ++i) {
    for (std::size_t j = 0; j < row_width && first_[i] + j < m_; ++j) {
      matrix(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(first_[i] + j)) =
          weights(i)[j];
    }
  }
  return matrix;
}

Vec3 bspline_point(const Waypoints& control, int degree, double u) {
  require_valid_spline(control.size(), degree, "bspline_point");
  require(u >= 0.0 && u <= 1.0, "bspline_point: u must lie in [0, 1]");  // also rejects NaN

  const std::size_t p = static_cast<std::size_t>(degree);
  const ClampedUniformKnots knots(control.size(), p);
  const std::size_t span = knots.span(u);
  // de Boor: start from the p+1 control points that act on this span and blend neighbours p
  // times; deliberately independent of nonzero_basis so that each can check the other.
  Waypoints points(control.begin() + static_cast<std::ptrdiff_t>(span - p),
                   control.begin() + static_cast<std::ptrdiff_t>(span + 1));
  for (std::size_t level = 1; level <= p; ++level) {
    for (std::size_t j = p; j >= level; --j) {
      const double from = knots[span - p + j];
      const double to = knots[span + 1 + j - level];
      const double alpha = (u - from) / (to - from);
      points[j] = (1.0 - alpha) * points[j - 1] + alpha * points[j];
    }
  }
  return points[p];
}

Waypoints resample_by_arc_length(const Waypoints& polyline, std::size_t count) {
  require(polyline.size() >= 2, "resample_by_arc_length: need at least 2 points");
  require(count >= 2, "resample_by_arc_length: count must be at least 2");

  const std::vector<double> length = cumulative_lengths(polyline);
  const double total = length.back();
  if (!(total > 0.0)) return Waypoints(count, polyline.front());

  Waypoints result;
  result.reserve(count);
  result.push_back(polyline.front());
  std::size_t segment = 0;  // polyline[segment] -> polyline[segment + 1]; only moves forward
  for (std::size_t i = 1; i + 1 < count; ++i) {
    const double target = total * sample_parameter(i, count);
    // Stop on the first segment that reaches the target: a zero-length segment can only be
    // chosen when the target sits exactly on it, and then it is returned without dividing.
    while (segment + 2 < polyline.size() && length[segment + 1] < target) ++segment;
    const double segment_length = length[segment + 1] - length[segment];
    if (segment_length <= 0.0) {
      result.push_back(polyline[segment]);
      continue;
    }
    const double t = std::clamp((target - length[segment]) / segment_length, 0.0, 1.0);
    result.push_back(polyline[segment] + t * (polyline[segment + 1] - polyline[segment]));
  }
  result.push_back(polyline.back());  // exact, whatever rounding the lengths carried
  return result;
}

Waypoints fit_control_points(const Waypoints& polyline, std::size_t control_points, int degree,
                             std::size_t fit_samples) {
  require_valid_spline(control_points, degree, "fit_control_points");
  require(polyline.size() >= 2, "fit_control_points: need at least 2 polyline points");
  require(fit_samples >= control_points,
          "fit_control_points: fit_samples must be at least the number of control points");
  return fit_to_samples(resample_by_arc_length(polyline, fit_samples), control_points, degree);
}

Waypoints fit_to_samples(const Waypoints& samples, std::size_t control_points, int degree) {
  require_valid_spline(control_points, degree, "fit_to_samples");
  require(samples.size() >= control_points,
          "fit_to_samples: need at least as many samples as control points");
  const BSplineBasis basis(control_points, degree, samples.size());
  Waypoints control(control_points, Vec3::Zero());
  control.front() = samples.front();
  control.back() = samples.back();
  const std::size_t interior = control_points - 2;
  if (interior == 0) return control;

  // The normal equations of B * C ~= P with C_0 and C_{M-1} pinned. Each row of B has at most
  // p + 1 weights, so B^T B is banded and built in O(N p^2); its Cholesky factor is small. With
  // M = N the system is square and the spline interpolates the samples.
  const auto n = static_cast<Eigen::Index>(interior);
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 3);
  const auto width = static_cast<std::size_t>(degree + 1);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::size_t first = basis.first_column(i);
    const double* w = basis.weights(i);
    Vec3 target = samples[i];
    for (std::size_t a = 0; a < width; ++a) {
      const std::size_t column = first + a;
      if (column == 0) target -= w[a] * control.front();
      if (column == control_points - 1) target -= w[a] * control.back();
    }
    for (std::size_t a = 0; a < width; ++a) {
      const std::size_t ca = first + a;
      if (ca == 0 || ca >= control_points - 1 || w[a] == 0) continue;
      const auto ra = static_cast<Eigen::Index>(ca - 1);
      rhs.row(ra) += w[a] * target.transpose();
      for (std::size_t b = 0; b < width; ++b) {
        const std::size_t cb = first + b;
        if (cb == 0 || cb >= control_points - 1) continue;
        normal(ra, static_cast<Eigen::Index>(cb - 1)) += w[a] * w[b];
      }
    }
  }
  const Eigen::LLT<Eigen::MatrixXd> cholesky(normal);
  require(cholesky.info() == Eigen::Success,
          "fit_to_samples: the samples do not determine the spline");
  const Eigen::MatrixXd solution = cholesky.solve(rhs);
  for (Eigen::Index j = 0; j < n; ++j) {
    control[static_cast<std::size_t>(j) + 1] = solution.row(j).transpose();
  }
  return control;
}

Waypoints bezier_smooth(const Waypoints& control, std::size_t count) {
  require(!control.empty(), "bezier_smooth: need at least 1 control point");
  require(count >= 2, "bezier_smooth: count must be at least 2");

  Waypoints result;
  result.reserve(count);
  Waypoints scratch(control.size());  // reused for every sample
  for (std::size_t i = 0; i < count; ++i) {
    const double u = sample_parameter(i, count);
    // de Casteljau: repeated convex blends of neighbours, so no binomial coefficient or power of
    // u is ever formed and the result stays inside the control points' hull at any degree.
    std::copy(control.begin(), control.end(), scratch.begin());
    for (std::size_t level = control.size() - 1; level > 0; --level) {
      for (std::size_t j = 0; j < level; ++j) {
        scratch[j] = (1.0 - u) * scratch[j] + u * scratch[j + 1];
      }
    }
    result.push_back(scratch[0]);
  }
  return result;
}

}  // namespace sprout
