#pragma once
// The paper's master curve of layer uniformity against mass fraction (section 3.3, eq. 6):
//   cv_fit(MF) = ((MF / d1)^p1 + (MF / d2)^p2)^-1,   MF in percent,
// with d1 = 20 and p1 = 0.5 fixed (they fit the cv > cv_m = 0.9 branch), p2 and d2 fitted by
// least squares on cv (Levenberg-Marquardt, analytic Jacobian). The paper finds p2 = 3 +- 0.4,
// d2 = 20.5 +- 1 for the blade and p2 = 3 +- 0.2, d2 = 23.5 +- 1 for the roller (v_T = 10 mm/s).
#include <cstddef>
#include <string>
#include <vector>

namespace dpm {

struct MasterCurve {
  double d1 = 20.0, p1 = 0.5;  // fixed
  double d2 = 20.0, p2 = 3.0;  // fitted
  double operator()(double mfPercent) const;
};

struct MasterCurveFit {
  MasterCurve curve;
  double p2Sigma = 0.0, d2Sigma = 0.0;  // standard uncertainties from s^2 (J^T J)^-1
  double correlation = 0.0;             // of p2 and d2
  std::size_t n = 0;                    // points fitted
  double residualRms = 0.0;             // sqrt(sum r^2 / n), r = cv_fit - cv
  double residualSigma = 0.0;           // s = sqrt(sum r^2 / (n - 2))
  int status = 0;                       // Eigen's LevenbergMarquardt status
  bool converged = false;
};

// Fits p2 and d2 (starting from the best point of a coarse grid search; d1 and p1 from `fixed`).
// Throws std::invalid_argument for fewer than 3 points, MF <= 0 or cv <= 0 or non-finite values.
MasterCurveFit fitMasterCurve(const std::vector<double>& mfPercent, const std::vector<double>& cv,
                              const MasterCurve& fixed = MasterCurve{});

}  // namespace dpm
