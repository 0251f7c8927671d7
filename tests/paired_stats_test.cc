// The Monte Carlo statistics of imp_design sweep against values computed by hand and tables of
// Student's t.

#include "design/paired_stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace imp::tools {
namespace {

TEST(PairedStats, StudentQuantilesMatchTheTables) {
  EXPECT_NEAR(StudentTQuantile(0.975, 1), 12.7062, 1e-4);
  EXPECT_NEAR(StudentTQuantile(0.975, 4), 2.7764, 1e-4);
  EXPECT_NEAR(StudentTQuantile(0.975, 10), 2.2281, 1e-4);
  EXPECT_NEAR(StudentTQuantile(0.975, 30), 2.0423, 1e-4);
  EXPECT_NEAR(StudentTQuantile(0.975, 199), 1.9720, 1e-4);
  EXPECT_NEAR(StudentTQuantile(0.5, 7), 0.0, 1e-6);
  EXPECT_NEAR(StudentTQuantile(0.025, 4), -2.7764, 1e-4);
}

// a − b = {1, 2, 3, 4, 5}: mean 3, s = √2.5 = 1.58114, half-width t(0.975, 4) s/√5 = 1.96318.
TEST(PairedStats, ThePairedIntervalOfAHandExample) {
  const std::vector<double> a = {11, 22, 33, 44, 55}, b = {10, 20, 30, 40, 50};
  const SampleSummary d = SummarizePairedDifference(a, b);
  EXPECT_EQ(d.n, 5);
  EXPECT_DOUBLE_EQ(d.mean, 3.0);
  EXPECT_NEAR(d.std, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(d.ci_low, 3.0 - 1.96318, 1e-4);
  EXPECT_NEAR(d.ci_high, 3.0 + 1.96318, 1e-4);
  // Unpaired, the laws' own spread (s = 15.8, 17.4) would swamp the difference of 3.
  EXPECT_LT(Summarize(a).ci_low, Summarize(b).mean);
}

TEST(PairedStats, ConstantSamplesHaveZeroSpread) {
  const SampleSummary s = Summarize({0.25, 0.25, 0.25});
  EXPECT_EQ(s.mean, 0.25);
  EXPECT_EQ(s.std, 0.0);
  EXPECT_EQ(s.ci_low, 0.25);
  EXPECT_EQ(s.ci_high, 0.25);
  const SampleSummary one = Summarize({4.0});
  EXPECT_EQ(one.std, 0.0);
  EXPECT_EQ(one.ci_low, 4.0);
}

}  // namespace
}  // namespace imp::tools
