#include "batch/statistics.h"

#include <cmath>
#include <stdexcept>

namespace standoff::batch {
namespace {

// Continued fraction of the regularised incomplete beta function (modified Lentz), as in
// Numerical Recipes' betacf: converges fast for x < (a + 1) / (a + b + 2).
double betaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEps = 1e-15;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < kEps) break;
  }
  return h;
}

double regularisedIncompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * betaContinuedFraction(a, b, x) / a;
  return 1.0 - front * betaContinuedFraction(b, a, 1.0 - x) / b;
}

MeanInterval intervalOf(const std::vector<double>& samples, double confidence) {
  MeanInterval r;
  r.n = static_cast<int>(samples.size());
  if (r.n == 0) return r;
  double sum = 0.0;
  for (double v : samples) sum += v;
  r.mean = sum / r.n;
  if (r.n < 2) return r;
  double squares = 0.0;
  for (double v : samples) squares += (v - r.mean) * (v - r.mean);
  r.stddev = std::sqrt(squares / (r.n - 1));
  const double half = studentTQuantile(confidence, r.n - 1) * r.stddev / std::sqrt(r.n);
  r.lower = r.mean - half;
  r.upper = r.mean + half;
  return r;
}

}  // namespace

double studentTCdf(double t, int dof) {
  if (dof < 1) throw std::invalid_argument("studentTCdf: dof must be >= 1");
  const double v = dof;
  const double tail = 0.5 * regularisedIncompleteBeta(0.5 * v, 0.5, v / (v + t * t));
  return t >= 0.0 ? 1.0 - tail : tail;
}

double studentTQuantile(double confidence, int dof) {
  if (dof < 1) throw std::invalid_argument("studentTQuantile: dof must be >= 1");
  if (!(confidence > 0.0 && confidence < 1.0))
    throw std::invalid_argument("studentTQuantile: confidence must be in (0, 1)");
  const double target = 0.5 + 0.5 * confidence;
  // The CDF is monotone: bisection is slow but exact to the last bits and never diverges.
  double lo = 0.0, hi = 1.0;
  while (studentTCdf(hi, dof) < target) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (studentTCdf(mid, dof) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

MeanInterval meanWithInterval(const std::vector<double>& samples, double confidence) {
  return intervalOf(samples, confidence);
}

MeanInterval pairedDifference(const std::vector<double>& a, const std::vector<double>& b,
                              double confidence) {
  if (a.size() != b.size()) throw std::invalid_argument("pairedDifference: a and b differ in size");
  std::vector<double> d(a.size());
  for (size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  return intervalOf(d, confidence);
}

}  // namespace standoff::batch
