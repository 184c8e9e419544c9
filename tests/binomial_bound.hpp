#pragma once
// Thresholds for counts of successes ("k of n seeds reach the target") from a stated model: the
// runs are n independent trials of a measured success rate p, so the count is Binomial(n, p).
// A test asks for at least binomial_floor(n, p, alpha) successes: a correct implementation falls
// below it with probability at most alpha, and an implementation whose rate dropped well below p
// does not reach it.
#include <cmath>

namespace sprout::test {

// P(X <= k) for X ~ Binomial(n, p).
inline double binomial_cdf(int k, int n, double p) {
  double sum = 0;
  for (int i = 0; i <= k && i <= n; ++i) {
    const double log_choose =
        std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0);
    sum += std::exp(log_choose + i * std::log(p) + (n - i) * std::log1p(-p));
  }
  return sum;
}

// The largest t with P(X < t) <= alpha for X ~ Binomial(n, p), 0 < p < 1.
inline int binomial_floor(int n, double p, double alpha) {
  int t = 0;
  while (t < n && binomial_cdf(t, n, p) <= alpha) ++t;
  return t;
}

}  // namespace sprout::test
