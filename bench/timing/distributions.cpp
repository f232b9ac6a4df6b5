#include "timing/distributions.hpp"

#include <cmath>
#include <stdexcept>

namespace texbench {
namespace {

// The continued fraction of the regularised incomplete beta function (modified Lentz), which
// converges fast for x < (a + 1) / (a + b + 2); the caller uses the symmetry otherwise.
double betaContinuedFraction(double a, double b, double x) {
  constexpr double tiny = 1e-300, eps = 1e-15;
  double c = 1, d = 1 - (a + b) * x / (a + 1);
  if (std::abs(d) < tiny) d = tiny;
  d = 1 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double num = m * (b - m) * x / ((a + m2 - 1) * (a + m2));
    d = 1 + num * d;
    d = std::abs(d) < tiny ? tiny : d;
    c = 1 + num / c;
    c = std::abs(c) < tiny ? tiny : c;
    d = 1 / d;
    h *= d * c;
    num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1));
    d = 1 + num * d;
    d = std::abs(d) < tiny ? tiny : d;
    c = 1 + num / c;
    c = std::abs(c) < tiny ? tiny : c;
    d = 1 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1) < eps) break;
  }
  return h;
}

// I_x(a, b).
double incompleteBeta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1) / (a + b + 2)) return front * betaContinuedFraction(a, b, x) / a;
  return 1 - front * betaContinuedFraction(b, a, 1 - x) / b;
}

// The x where an increasing cdf reaches p, by bisection on a bracket that is widened first.
template <class Cdf>
double invert(Cdf cdf, double p) {
  if (!(p > 0 && p < 1)) throw std::invalid_argument("quantile of a probability outside (0, 1)");
  double lo = -1, hi = 1;
  while (cdf(lo) > p) lo *= 2;
  while (cdf(hi) < p) hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * std::max(1.0, std::abs(lo)); ++i) {
    const double mid = (lo + hi) / 2;
    (cdf(mid) < p ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

}  // namespace

double normalCdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

double normalQuantile(double p) {
  return invert(normalCdf, p);
}

double studentTCdf(double t, double df) {
  if (!(df > 0)) throw std::invalid_argument("Student t with no degrees of freedom");
  if (std::isinf(t)) return t > 0 ? 1 : 0;
  const double tail = 0.5 * incompleteBeta(df / 2, 0.5, df / (df + t * t));  // P(T > |t|)
  return t > 0 ? 1 - tail : tail;
}

double studentTQuantile(double p, double df) {
  return invert([df](double t) { return studentTCdf(t, df); }, p);
}

}  // namespace texbench
