#pragma once
// Statistics of a Monte Carlo study: the sample mean, standard deviation and Student-t 95 %
// confidence interval of one quantity over N runs, and of the paired difference of two laws run
// on the same draws (the paired t interval: the draws' common part cancels in the difference).

#include <vector>

namespace imp::tools {

/// Mean, sample standard deviation (n − 1) and the two-sided 95 % t interval of the mean.
struct SampleSummary {
  int n = 0;
  double mean = 0, std = 0;
  double ci_low = 0, ci_high = 0;  ///< mean ∓ t_{0.975, n−1} std/√n; the mean itself if n < 2.
};

/// The p-quantile of Student's t with `dof` degrees of freedom (p in (0, 1), dof >= 1), by
/// bisection on its distribution function (the regularised incomplete beta function).
double StudentTQuantile(double p, double dof);

/// Summary of `values` (every one finite).
SampleSummary Summarize(const std::vector<double>& values);

/// Summary of a[i] − b[i] (same length): the paired comparison of two laws on the same runs.
SampleSummary SummarizePairedDifference(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace imp::tools
