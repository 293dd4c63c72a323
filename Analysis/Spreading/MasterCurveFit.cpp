#include "Analysis/Spreading/MasterCurveFit.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>
#include <unsupported/Eigen/NonLinearOptimization>

namespace dpm {

double MasterCurve::operator()(double mf) const { return 1.0 / (std::pow(mf / d1, p1) + std::pow(mf / d2, p2)); }

namespace {

// Residuals r_i = cv_fit(MF_i) - cv_i in the parameters x = (p2, ln d2): ln d2 keeps d2 > 0.
struct Residuals {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;

  const std::vector<double>& mf;
  const std::vector<double>& cv;
  MasterCurve fixed;

  int inputs() const { return 2; }
  int values() const { return int(mf.size()); }
  MasterCurve curve(const Eigen::VectorXd& x) const {
    MasterCurve c = fixed;
    c.p2 = x[0];
    c.d2 = std::exp(x[1]);
    return c;
  }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
    const MasterCurve c = curve(x);
    for (std::size_t i = 0; i < mf.size(); ++i) {
      r[Eigen::Index(i)] = c(mf[i]) - cv[i];
      if (!std::isfinite(r[Eigen::Index(i)])) return -1;  // stops the minimiser
    }
    return 0;
  }
  // d cv / d p2 = -cv^2 B ln(MF/d2), d cv / d ln d2 = cv^2 B p2, with B = (MF/d2)^p2.
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const {
    const MasterCurve c = curve(x);
    for (std::size_t i = 0; i < mf.size(); ++i) {
      const double f = c(mf[i]), B = std::pow(mf[i] / c.d2, c.p2);
      J(Eigen::Index(i), 0) = -f * f * B * std::log(mf[i] / c.d2);
      J(Eigen::Index(i), 1) = f * f * B * c.p2;
    }
    return 0;
  }
  double sumOfSquares(const Eigen::VectorXd& x) const {
    Eigen::VectorXd r(values());
    if ((*this)(x, r) != 0) return std::numeric_limits<double>::infinity();
    return r.squaredNorm();
  }
};

}  // namespace

MasterCurveFit fitMasterCurve(const std::vector<double>& mf, const std::vector<double>& cv, const MasterCurve& fixed) {
  if (mf.size() != cv.size()) throw std::invalid_argument("fitMasterCurve: MF and cv differ in length");
  if (mf.size() < 3)
    throw std::invalid_argument("fitMasterCurve: too few points (" + std::to_string(mf.size()) +
                                "); two parameters and their uncertainties need at least 3");
  for (std::size_t i = 0; i < mf.size(); ++i)
    if (!(mf[i] > 0.0) || !(cv[i] > 0.0) || !std::isfinite(mf[i]) || !std::isfinite(cv[i]))
      throw std::invalid_argument("fitMasterCurve: point " + std::to_string(i) + " needs MF > 0 and cv > 0");

  Residuals residuals{mf, cv, fixed};
  // Start from the best point of a coarse grid: p2 in [0.25, 12], d2 in [1, 200] %.
  Eigen::VectorXd x(2), trial(2);
  double best = std::numeric_limits<double>::infinity();
  for (double p2 = 0.25; p2 <= 12.0; p2 += 0.25)
    for (int k = 0; k <= 60; ++k) {
      trial << p2, std::log(1.0) + (std::log(200.0) - std::log(1.0)) * k / 60.0;
      const double s = residuals.sumOfSquares(trial);
      if (s < best) {
        best = s;
        x = trial;
      }
    }

  Eigen::LevenbergMarquardt<Residuals> lm(residuals);
  lm.parameters.maxfev = 2000;
  lm.parameters.xtol = 1e-12;
  lm.parameters.ftol = 1e-12;
  const int status = lm.minimize(x);

  MasterCurveFit fit;
  fit.curve = residuals.curve(x);
  fit.n = mf.size();
  fit.status = status;
  Eigen::VectorXd r(residuals.values());
  const bool finite = residuals(x, r) == 0;
  // 1-4: converged by the tolerances; 6-8: no further progress possible at machine precision.
  fit.converged = finite && status > 0 && status != Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation &&
                  status != Eigen::LevenbergMarquardtSpace::UserAsked;
  const double ss = finite ? r.squaredNorm() : std::numeric_limits<double>::infinity();
  fit.residualRms = std::sqrt(ss / double(fit.n));
  fit.residualSigma = std::sqrt(ss / double(fit.n - 2));
  // Covariance in (p2, d2): Jacobian columns d/dp2 and d/dd2 = (d/d ln d2) / d2.
  Eigen::MatrixXd J(residuals.values(), 2);
  residuals.df(x, J);
  J.col(1) /= fit.curve.d2;
  const Eigen::Matrix2d JtJ = J.transpose() * J;
  const double det = JtJ.determinant();
  if (!(std::abs(det) > 1e-12 * JtJ(0, 0) * JtJ(1, 1))) {  // singular: the data cannot fix both parameters
    fit.converged = false;
    fit.p2Sigma = fit.d2Sigma = std::numeric_limits<double>::quiet_NaN();
    return fit;
  }
  const Eigen::Matrix2d cov = fit.residualSigma * fit.residualSigma * JtJ.inverse();
  fit.p2Sigma = std::sqrt(cov(0, 0));
  fit.d2Sigma = std::sqrt(cov(1, 1));
  fit.correlation = cov(0, 1) / (fit.p2Sigma * fit.d2Sigma);
  return fit;
}

}  // namespace dpm
