// The master-curve fit: exact data are recovered exactly, noisy data within 3 sigma and 10 %, and
// the reported sigmas match the scatter of the fitted values over many noisy data sets.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "Analysis/Spreading/MasterCurveFit.h"

namespace dpm {
namespace {

struct Data {
  std::vector<double> mf, cv;
};

// n runs with MF spread over [2, 45] %, cv from the curve plus Gaussian noise of `noise` (absolute).
Data synthetic(const MasterCurve& truth, int n, double noise, std::mt19937_64& random) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  Data d;
  for (int i = 0; i < n; ++i) {
    const double mf = 2.0 + 43.0 * (i + 0.5) / n;
    d.mf.push_back(mf);
    d.cv.push_back(std::max(truth(mf) + noise * gauss(random), 1e-3));
  }
  return d;
}

TEST(MasterCurve, CurveHasThePapersShape) {
  const MasterCurve c;  // d1 = 20, p1 = 0.5, d2 = 20, p2 = 3
  EXPECT_NEAR(c(20.0), 0.5, 1e-15);              // both terms are 1 at MF = d1 = d2
  EXPECT_GT(c(2.0), 2.0);                         // nearly empty layers: cv ~ (MF/20)^-0.5
  EXPECT_LT(c(40.0), 0.2);                        // good layers: below cv_u
}

TEST(MasterCurveFit, RecoversExactData) {
  std::mt19937_64 random(1);
  MasterCurve truth;
  truth.p2 = 3.0;
  truth.d2 = 20.5;
  const Data d = synthetic(truth, 25, 0.0, random);
  const MasterCurveFit fit = fitMasterCurve(d.mf, d.cv);
  EXPECT_TRUE(fit.converged);
  EXPECT_NEAR(fit.curve.p2, 3.0, 1e-8);
  EXPECT_NEAR(fit.curve.d2, 20.5, 1e-8);
  EXPECT_LT(fit.residualRms, 1e-10);
  EXPECT_EQ(fit.curve.d1, 20.0);
  EXPECT_EQ(fit.curve.p1, 0.5);
}

// The paper's blade and roller values (p2 = 3, d2 = 20.5 and 23.5) from 30 noisy runs
// (noise 0.03 in cv, about the scatter of the paper's Fig. 12).
TEST(MasterCurveFit, RecoversParametersFromNoisyData) {
  for (const double d2 : {20.5, 23.5}) {
    std::mt19937_64 random(d2 == 20.5 ? 7 : 8);
    MasterCurve truth;
    truth.p2 = 3.0;
    truth.d2 = d2;
    const Data d = synthetic(truth, 30, 0.03, random);
    const MasterCurveFit fit = fitMasterCurve(d.mf, d.cv);
    ASSERT_TRUE(fit.converged);
    EXPECT_EQ(fit.n, 30u);
    EXPECT_GT(fit.p2Sigma, 0.0);
    EXPECT_GT(fit.d2Sigma, 0.0);
    EXPECT_LT(std::abs(fit.curve.p2 - 3.0), 3.0 * fit.p2Sigma) << "p2 = " << fit.curve.p2 << " +- " << fit.p2Sigma;
    EXPECT_LT(std::abs(fit.curve.d2 - d2), 3.0 * fit.d2Sigma) << "d2 = " << fit.curve.d2 << " +- " << fit.d2Sigma;
    EXPECT_LT(std::abs(fit.curve.p2 / 3.0 - 1.0), 0.10);
    EXPECT_LT(std::abs(fit.curve.d2 / d2 - 1.0), 0.10);
    EXPECT_NEAR(fit.residualSigma, 0.03, 0.01);  // the noise, estimated
  }
}

// The sigmas are the scatter: over 200 data sets, the standard deviation of the fitted p2 and d2
// agrees with the mean reported sigma within 25 %.
TEST(MasterCurveFit, SigmasMatchTheScatterOfRepeatedFits) {
  std::mt19937_64 random(3);
  MasterCurve truth;
  truth.d2 = 20.5;
  const int trials = 200;
  double p2Sum = 0, p2Squares = 0, d2Sum = 0, d2Squares = 0, p2Sigma = 0, d2Sigma = 0;
  for (int t = 0; t < trials; ++t) {
    const Data d = synthetic(truth, 30, 0.03, random);
    const MasterCurveFit fit = fitMasterCurve(d.mf, d.cv);
    ASSERT_TRUE(fit.converged);
    p2Sum += fit.curve.p2;
    p2Squares += fit.curve.p2 * fit.curve.p2;
    d2Sum += fit.curve.d2;
    d2Squares += fit.curve.d2 * fit.curve.d2;
    p2Sigma += fit.p2Sigma / trials;
    d2Sigma += fit.d2Sigma / trials;
  }
  const double p2Scatter = std::sqrt((p2Squares - p2Sum * p2Sum / trials) / (trials - 1));
  const double d2Scatter = std::sqrt((d2Squares - d2Sum * d2Sum / trials) / (trials - 1));
  EXPECT_NEAR(p2Scatter / p2Sigma, 1.0, 0.25) << p2Scatter << " vs " << p2Sigma;
  EXPECT_NEAR(d2Scatter / d2Sigma, 1.0, 0.25) << d2Scatter << " vs " << d2Sigma;
  EXPECT_NEAR(p2Sum / trials, 3.0, 3.0 * p2Scatter / std::sqrt(double(trials)) + 0.02);
}

TEST(MasterCurveFit, RejectsTooFewOrInvalidPoints) {
  EXPECT_THROW(fitMasterCurve({10.0, 20.0}, {1.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(fitMasterCurve({0.0, 20.0, 30.0}, {1.0, 0.5, 0.2}), std::invalid_argument);
  EXPECT_THROW(fitMasterCurve({10.0, 20.0, 30.0}, {1.0, NAN, 0.2}), std::invalid_argument);
  EXPECT_THROW(fitMasterCurve({10.0, 20.0, 30.0}, {1.0, 0.5}), std::invalid_argument);
}

}  // namespace
}  // namespace dpm
