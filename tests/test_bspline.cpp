// Properties of the clamped uniform B-spline map and the least-squares fit (the arc-length
// resampler and the Bezier smoother: test_resample_bezier.cpp). Expected values come from the
// mathematics (interpolation, partition of unity, linear precision, the Bernstein formula), never
// from a run of the implementation.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "spline_checks.hpp"
#include "sprout/path/bspline.hpp"

namespace sprout {
namespace {

using test::check_close;
using test::distance_to_line;
using test::random_points;
using test::sample_u;

struct SplineShape {
  std::size_t control_points;
  int degree;
  std::size_t samples;
};

// Several (M, p, N), including the Bezier case M = p + 1 and fewer samples than control points.
const std::vector<SplineShape> kShapes = {
    {2, 1, 2}, {5, 1, 9},    {4, 2, 7},  {7, 2, 50},  {4, 3, 4},
    {9, 3, 3}, {12, 3, 101}, {6, 5, 20}, {15, 5, 64},
};

// The knot vector written out from its definition, independently of the library.
std::vector<double> clamped_uniform_knots(std::size_t m, int degree) {
  const auto p = static_cast<std::size_t>(degree);
  std::vector<double> knots(p + 1, 0.0);
  for (std::size_t j = 1; j + p < m; ++j) {
    knots.push_back(static_cast<double>(j) / static_cast<double>(m - p));
  }
  knots.insert(knots.end(), p + 1, 1.0);
  return knots;
}

// N_{i,p}(u) by the textbook recursion over half-open intervals (0/0 taken as 0); valid for u < 1.
double cox_de_boor(const std::vector<double>& t, std::size_t i, int p, double u) {
  if (p == 0) return (t[i] <= u && u < t[i + 1]) ? 1.0 : 0.0;
  const auto q = static_cast<std::size_t>(p);
  double value = 0.0;
  if (t[i + q] > t[i]) value += (u - t[i]) / (t[i + q] - t[i]) * cox_de_boor(t, i, p - 1, u);
  if (t[i + q + 1] > t[i + 1]) {
    value += (t[i + q + 1] - u) / (t[i + q + 1] - t[i + 1]) * cox_de_boor(t, i + 1, p - 1, u);
  }
  return value;
}

// Greville abscissae: the control parameters at which a B-spline reproduces the identity u -> u.
std::vector<double> greville_abscissae(std::size_t m, int degree) {
  const std::vector<double> t = clamped_uniform_knots(m, degree);
  const auto p = static_cast<std::size_t>(degree);
  std::vector<double> xi(m, 0.0);
  for (std::size_t j = 0; j < m; ++j) {
    for (std::size_t k = 1; k <= p; ++k) xi[j] += t[j + k];
    xi[j] /= static_cast<double>(p);
  }
  return xi;
}

}  // namespace

TEST_CASE("bspline basis: first and last samples interpolate the end control points") {
  for (const SplineShape& shape : kShapes) {
    CAPTURE(shape.control_points);
    CAPTURE(shape.degree);
    CAPTURE(shape.samples);
    const Waypoints control = random_points(shape.control_points, 7);
    const Waypoints samples =
        BSplineBasis(shape.control_points, shape.degree, shape.samples).evaluate(control);
    REQUIRE(samples.size() == shape.samples);
    check_close(samples.front(), control.front(), 1e-12);
    check_close(samples.back(), control.back(), 1e-12);
    check_close(bspline_point(control, shape.degree, 0.0), control.front(), 1e-12);
    check_close(bspline_point(control, shape.degree, 1.0), control.back(), 1e-12);
  }
}

TEST_CASE("bspline basis: every row is a non-negative partition of unity") {
  for (const SplineShape& shape : kShapes) {
    CAPTURE(shape.control_points);
    CAPTURE(shape.degree);
    CAPTURE(shape.samples);
    const BSplineBasis basis(shape.control_points, shape.degree, shape.samples);
    CHECK(basis.control_points() == shape.control_points);
    CHECK(basis.samples() == shape.samples);
    CHECK(basis.degree() == shape.degree);
    for (std::size_t i = 0; i < basis.samples(); ++i) {
      CAPTURE(i);
      REQUIRE(basis.first_column(i) + static_cast<std::size_t>(shape.degree) <
              shape.control_points);
      double sum = 0.0;
      for (int j = 0; j <= shape.degree; ++j) {
        CHECK(basis.weights(i)[j] >= 0.0);
        sum += basis.weights(i)[j];
      }
      CHECK(sum == doctest::Approx(1.0).epsilon(1e-14));
    }
  }
}

TEST_CASE("bspline basis: weights match the recursive Cox-de Boor definition") {
  for (const SplineShape& shape : kShapes) {
    CAPTURE(shape.control_points);
    CAPTURE(shape.degree);
    CAPTURE(shape.samples);
    const BSplineBasis basis(shape.control_points, shape.degree, shape.samples);
    const Eigen::MatrixXd dense = basis.dense();
    const std::vector<double> knots = clamped_uniform_knots(shape.control_points, shape.degree);
    REQUIRE(knots.size() == shape.control_points + static_cast<std::size_t>(shape.degree) + 1);
    // u = 1 lies outside every half-open interval of the recursion; the endpoint test covers it.
    for (std::size_t i = 0; i + 1 < shape.samples; ++i) {
      const double u = sample_u(i, shape.samples);
      for (std::size_t j = 0; j < shape.control_points; ++j) {
        CAPTURE(i);
        CAPTURE(j);
        const auto row = static_cast<Eigen::Index>(i);
        const auto column = static_cast<Eigen::Index>(j);
        CHECK(dense(row, column) ==
              doctest::Approx(cox_de_boor(knots, j, shape.degree, u)).epsilon(1e-12));
      }
    }
  }
}

TEST_CASE("bspline basis: evaluate agrees with bspline_point at the sample parameters") {
  for (const SplineShape& shape : kShapes) {
    CAPTURE(shape.control_points);
    CAPTURE(shape.degree);
    CAPTURE(shape.samples);
    const Waypoints control = random_points(shape.control_points, 11);
    const Waypoints samples =
        BSplineBasis(shape.control_points, shape.degree, shape.samples).evaluate(control);
    for (std::size_t i = 0; i < shape.samples; ++i) {
      CAPTURE(i);
      check_close(samples[i], bspline_point(control, shape.degree, sample_u(i, shape.samples)),
                  1e-11);
    }
  }
}

TEST_CASE("bspline of degree 1 sampled at N = M reproduces the control polygon") {
  // With p = 1 the interior knots sit at j/(M-1), exactly the sample parameters, and the
  // hat function of control point j is 1 at its own knot and 0 at every other.
  for (std::size_t m : {2u, 3u, 6u, 17u}) {
    CAPTURE(m);
    const Waypoints control = random_points(m, 3);
    const BSplineBasis basis(m, 1, m);
    const Waypoints samples = basis.evaluate(control);
    for (std::size_t i = 0; i < m; ++i) check_close(samples[i], control[i], 1e-12);
    CHECK((basis.dense() -
           Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m)))
              .cwiseAbs()
              .maxCoeff() <= 1e-12);
    // Between knots the curve is the chord: the midpoint of each leg.
    for (std::size_t i = 0; i + 1 < m; ++i) {
      const double u = (static_cast<double>(i) + 0.5) / static_cast<double>(m - 1);
      check_close(bspline_point(control, 1, u), 0.5 * (control[i] + control[i + 1]), 1e-12);
    }
  }
}

TEST_CASE("bspline linear precision: collinear control points give a straight line") {
  const Vec3 origin(1.0, -2.0, 3.0);
  const Vec3 direction(4.0, 1.0, -2.0);
  for (const SplineShape& shape : kShapes) {
    CAPTURE(shape.control_points);
    CAPTURE(shape.degree);
    CAPTURE(shape.samples);
    const BSplineBasis basis(shape.control_points, shape.degree, shape.samples);

    // Control points at the Greville abscissae reproduce the line with its parameter: C(u) = a+ub.
    const std::vector<double> xi = greville_abscissae(shape.control_points, shape.degree);
    Waypoints greville(shape.control_points);
    for (std::size_t j = 0; j < xi.size(); ++j) greville[j] = origin + xi[j] * direction;
    const Waypoints on_line = basis.evaluate(greville);
    for (std::size_t i = 0; i < shape.samples; ++i) {
      check_close(on_line[i], origin + sample_u(i, shape.samples) * direction, 1e-12);
    }

    // Equally spaced collinear points keep the curve on the line, moving forward along it (for
    // p >= 2 the speed is not constant: the Greville abscissae bunch up at clamped ends).
    Waypoints equal(shape.control_points);
    for (std::size_t j = 0; j < equal.size(); ++j) {
      equal[j] = origin + sample_u(j, shape.control_points) * direction;
    }
    const Waypoints along = basis.evaluate(equal);
    for (std::size_t i = 0; i < shape.samples; ++i) {
      CHECK(distance_to_line(along[i], origin, direction) <= 1e-12);
      if (i > 0) CHECK((along[i] - along[i - 1]).dot(direction) > 0.0);
    }
  }
}

TEST_CASE("bspline add_transpose adds dense transpose times d") {
  for (const SplineShape& shape : kShapes) {
    CAPTURE(shape.control_points);
    CAPTURE(shape.degree);
    CAPTURE(shape.samples);
    const BSplineBasis basis(shape.control_points, shape.degree, shape.samples);
    const Waypoints d_samples = random_points(shape.samples, 19);
    const Waypoints already = random_points(shape.control_points, 23);

    Eigen::MatrixXd d(static_cast<Eigen::Index>(shape.samples), 3);
    for (std::size_t i = 0; i < shape.samples; ++i) {
      d.row(static_cast<Eigen::Index>(i)) = d_samples[i].transpose();
    }
    const Eigen::MatrixXd expected = basis.dense().transpose() * d;

    Waypoints d_control = already;  // must be added to, not overwritten
    basis.add_transpose(d_samples, d_control);
    for (std::size_t j = 0; j < shape.control_points; ++j) {
      CAPTURE(j);
      const Vec3 added = expected.row(static_cast<Eigen::Index>(j)).transpose();
      check_close(d_control[j], already[j] + added, 1e-11);
    }
  }
}

TEST_CASE("bspline fit_control_points recovers the control points of a degree-1 spline") {
  // Legs of equal length make the degree-1 spline's parameter proportional to arc length, so the
  // arc-length resampling lands exactly on the curve at u_i and the least squares is consistent.
  const Vec3 start(2.0, -1.0, 5.0);
  const std::vector<Vec3> legs = {Vec3(3, 0, 0), Vec3(0, 3, 0),  Vec3(0, 0, -3),
                                  Vec3(2, 2, 1), Vec3(-1, 2, 2), Vec3(0, -3, 0)};
  Waypoints control = {start};
  for (const Vec3& leg : legs) control.push_back(control.back() + leg);

  const Waypoints fitted = fit_control_points(control, control.size(), 1, 301);
  REQUIRE(fitted.size() == control.size());
  for (std::size_t j = 0; j < control.size(); ++j) {
    CAPTURE(j);
    check_close(fitted[j], control[j], 1e-8);
  }
}

TEST_CASE("bspline fit_control_points recovers a uniformly parametrised cubic") {
  // Control points at the Greville abscissae of a line give C(u) = a + u b, which moves at
  // constant speed, so its samples are already equally spaced by arc length.
  for (const SplineShape& shape :
       {SplineShape{8, 3, 400}, SplineShape{6, 2, 250}, SplineShape{10, 5, 500}}) {
    CAPTURE(shape.control_points);
    CAPTURE(shape.degree);
    const Vec3 origin(0.0, 1.0, 2.0);
    const Vec3 direction(10.0, -3.0, 4.0);
    const std::vector<double> xi = greville_abscissae(shape.control_points, shape.degree);
    Waypoints control(shape.control_points);
    for (std::size_t j = 0; j < xi.size(); ++j) control[j] = origin + xi[j] * direction;
    const Waypoints polyline =
        BSplineBasis(shape.control_points, shape.degree, 97).evaluate(control);

    const Waypoints fitted =
        fit_control_points(polyline, shape.control_points, shape.degree, shape.samples);
    REQUIRE(fitted.size() == control.size());
    for (std::size_t j = 0; j < control.size(); ++j) {
      CAPTURE(j);
      check_close(fitted[j], control[j], 1e-8);
    }
  }
}

TEST_CASE("bspline fit_control_points pins the ends and follows a curved polyline") {
  Waypoints polyline;
  for (int i = 0; i <= 400; ++i) {
    const double angle = std::numbers::pi * i / 400.0;
    polyline.push_back(Vec3(10.0 * std::cos(angle), 10.0 * std::sin(angle), 0.01 * i));
  }
  const Waypoints fitted = fit_control_points(polyline, 12, 3, 300);
  REQUIRE(fitted.size() == 12);
  CHECK(fitted.front() == polyline.front());
  CHECK(fitted.back() == polyline.back());
  // The cubic fit of a half circle of radius 10 with 12 control points stays close to it.
  for (std::size_t i = 0; i <= 100; ++i) {
    const Vec3 point = bspline_point(fitted, 3, sample_u(i, 101));
    CHECK(std::abs(point.head<2>().norm() - 10.0) <= 1e-2);
  }
}

TEST_CASE("bspline, bezier and resample reject invalid arguments") {
  const Waypoints four = random_points(4, 5);
  SUBCASE("bspline basis shape") {
    CHECK_THROWS_AS(BSplineBasis(4, 0, 10), std::invalid_argument);
    CHECK_THROWS_AS(BSplineBasis(4, -1, 10), std::invalid_argument);
    CHECK_THROWS_AS(BSplineBasis(3, 3, 10), std::invalid_argument);
    CHECK_THROWS_AS(BSplineBasis(4, 3, 1), std::invalid_argument);
    CHECK_NOTHROW(BSplineBasis(4, 3, 2));
  }
  SUBCASE("bspline basis sizes") {
    const BSplineBasis basis(4, 2, 10);
    CHECK_THROWS_AS(basis.evaluate(random_points(5, 1)), std::invalid_argument);
    Waypoints d_control(4, Vec3::Zero());
    CHECK_THROWS_AS(basis.add_transpose(random_points(9, 1), d_control), std::invalid_argument);
    Waypoints wrong_control(3, Vec3::Zero());
    CHECK_THROWS_AS(basis.add_transpose(random_points(10, 1), wrong_control),
                    std::invalid_argument);
  }
  SUBCASE("bspline_point") {
    CHECK_THROWS_AS(bspline_point(four, 4, 0.5), std::invalid_argument);
    CHECK_THROWS_AS(bspline_point(four, 0, 0.5), std::invalid_argument);
    CHECK_THROWS_AS(bspline_point(four, 3, 1.5), std::invalid_argument);
    CHECK_THROWS_AS(bspline_point(four, 3, -0.1), std::invalid_argument);
    CHECK_THROWS_AS(bspline_point(four, 3, std::nan("")), std::invalid_argument);
  }
  SUBCASE("bspline fit_control_points") {
    CHECK_THROWS_AS(fit_control_points({Vec3::Zero()}, 4, 3), std::invalid_argument);
    CHECK_THROWS_AS(fit_control_points(four, 3, 3), std::invalid_argument);
    CHECK_THROWS_AS(fit_control_points(four, 4, 0), std::invalid_argument);
    CHECK_THROWS_AS(fit_control_points(four, 10, 3, 9), std::invalid_argument);
  }
  SUBCASE("resample_by_arc_length") {
    CHECK_THROWS_AS(resample_by_arc_length({Vec3::Zero()}, 5), std::invalid_argument);
    CHECK_THROWS_AS(resample_by_arc_length(four, 1), std::invalid_argument);
  }
  SUBCASE("bezier_smooth") {
    CHECK_THROWS_AS(bezier_smooth({}, 5), std::invalid_argument);
    CHECK_THROWS_AS(bezier_smooth(four, 1), std::invalid_argument);
  }
}

}  // namespace sprout