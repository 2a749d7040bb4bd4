#pragma once
// Small-sample statistics for the batch report: means with Student-t confidence intervals and
// paired differences. Plain functions of vectors, no I/O.
#include <optional>
#include <vector>

namespace standoff::batch {

// Two-sided quantile t such that P(|T| <= t) = confidence for Student's t with `dof` degrees of
// freedom (dof >= 1, 0 < confidence < 1). E.g. studentTQuantile(0.95, 10) = 2.228.
double studentTQuantile(double confidence, int dof);

// Cumulative distribution of Student's t with `dof` degrees of freedom.
double studentTCdf(double t, int dof);

struct MeanInterval {
  int n = 0;
  double mean = 0.0;
  double stddev = 0.0;  // sample standard deviation (n - 1); 0 when n < 2
  // mean -/+ t * stddev / sqrt(n); absent when n < 2 (one sample says nothing about spread).
  std::optional<double> lower;
  std::optional<double> upper;
};

// Mean of `samples` with its two-sided `confidence` interval. n = 0 gives mean 0 and no interval.
MeanInterval meanWithInterval(const std::vector<double>& samples, double confidence = 0.95);

// Interval of the mean of a - b over pairs (a[i], b[i]); a and b must have the same size.
MeanInterval pairedDifference(const std::vector<double>& a, const std::vector<double>& b,
                              double confidence = 0.95);

}  // namespace standoff::batch
