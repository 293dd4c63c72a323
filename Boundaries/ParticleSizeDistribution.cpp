#include "Boundaries/ParticleSizeDistribution.h"

#include <algorithm>
#include <boost/math/special_functions/erf.hpp>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dpm {

namespace {
const double sqrt2 = std::sqrt(2.0);

// Standard normal CDF and its upper tail, via erfc so that neither tail loses digits.
double normalCdf(double x) { return 0.5 * std::erfc(-x / sqrt2); }
double normalSurvival(double x) { return 0.5 * std::erfc(x / sqrt2); }
// x with normalCdf(x) = q, and x with normalSurvival(x) = s.
double normalQuantile(double q) { return -sqrt2 * boost::math::erfc_inv(2.0 * q); }
double normalUpperQuantile(double s) { return sqrt2 * boost::math::erfc_inv(2.0 * s); }

std::string describe(double d10, double d50, double d90, double dmin, double dmax) {
  std::ostringstream s;
  s << "dmin = " << dmin << ", D10 = " << d10 << ", D50 = " << d50 << ", D90 = " << d90 << ", dmax = " << dmax;
  return s.str();
}
}  // namespace

ParticleSizeDistribution::ParticleSizeDistribution(double d10, double d50, double d90, double dmin, double dmax)
    : d10_(d10), d50_(d50), d90_(d90), dmin_(dmin), dmax_(dmax) {
  if (!(0.0 < dmin && dmin < d10 && d10 < d50 && d50 < d90 && d90 < dmax) || !std::isfinite(dmax))
    throw std::invalid_argument("ParticleSizeDistribution: need 0 < dmin < D10 < D50 < D90 < dmax, got " +
                                describe(d10, d50, d90, dmin, dmax));
  fit();
}

// Fixed-point iteration: given the truncation masses of the current parameters, the untruncated
// distribution must put D10, D50, D90 at known probabilities; solve for (m, sigma_low, sigma_high)
// from those, recompute the truncation masses, repeat.
void ParticleSizeDistribution::fit() {
  const double z90 = normalUpperQuantile(0.1);
  median_ = d50_;
  sigmaLow_ = std::log(d50_ / d10_) / z90;
  sigmaHigh_ = std::log(d90_ / d50_) / z90;
  const auto fail = [&](const char* why) {
    throw std::invalid_argument(std::string("ParticleSizeDistribution: ") + why + " for " +
                                describe(d10_, d50_, d90_, dmin_, dmax_));
  };
  bool converged = false;
  for (int iteration = 0; iteration < 1000 && !converged; ++iteration) {
    massBelowMin_ = untruncatedCdf(dmin_);
    massAboveMax_ = untruncatedSurvival(dmax_);
    massInside_ = 1.0 - massBelowMin_ - massAboveMax_;
    const double q10 = massBelowMin_ + 0.1 * massInside_;  // G(D10) required
    const double q50 = massBelowMin_ + 0.5 * massInside_;  // G(D50) required
    const double s50 = massAboveMax_ + 0.5 * massInside_;  // 1 - G(D50) required
    const double s90 = massAboveMax_ + 0.1 * massInside_;  // 1 - G(D90) required
    if (!(q10 < 0.5 && s90 < 0.5)) fail("truncation too strong, no split log-normal fits");
    const double logMedian = q50 < 0.5 ? std::log(d50_) - sigmaLow_ * normalQuantile(q50)
                                       : std::log(d50_) - sigmaHigh_ * normalUpperQuantile(s50);
    const double median = std::exp(logMedian);
    const double sigmaLow = std::log(d10_ / median) / normalQuantile(q10);
    const double sigmaHigh = std::log(d90_ / median) / normalUpperQuantile(s90);
    if (!(sigmaLow > 0.0 && sigmaHigh > 0.0 && std::isfinite(sigmaLow) && std::isfinite(sigmaHigh)))
      fail("fit left the valid range");
    converged = std::abs(median - median_) <= 1e-15 * median_ && std::abs(sigmaLow - sigmaLow_) <= 1e-15 * sigmaLow_ &&
                std::abs(sigmaHigh - sigmaHigh_) <= 1e-15 * sigmaHigh_;
    median_ = median;
    sigmaLow_ = sigmaLow;
    sigmaHigh_ = sigmaHigh;
  }
  massBelowMin_ = untruncatedCdf(dmin_);
  massAboveMax_ = untruncatedSurvival(dmax_);
  massInside_ = 1.0 - massBelowMin_ - massAboveMax_;
  // The iteration may stall a few ulps from its fixed point; accept it only if the quantiles hold.
  const double error = std::max({std::abs(quantile(0.1) / d10_ - 1.0), std::abs(quantile(0.5) / d50_ - 1.0),
                                 std::abs(quantile(0.9) / d90_ - 1.0)});
  if (!(error < 1e-10)) fail("fixed-point iteration did not converge");
}

double ParticleSizeDistribution::untruncatedCdf(double d) const {
  const double z = std::log(d / median_);
  return normalCdf(z / (z < 0.0 ? sigmaLow_ : sigmaHigh_));
}

double ParticleSizeDistribution::untruncatedSurvival(double d) const {
  const double z = std::log(d / median_);
  return normalSurvival(z / (z < 0.0 ? sigmaLow_ : sigmaHigh_));
}

double ParticleSizeDistribution::cdf(double d) const {
  if (d <= dmin_) return 0.0;
  if (d >= dmax_) return 1.0;
  if (d < median_) return (untruncatedCdf(d) - massBelowMin_) / massInside_;
  return 1.0 - (untruncatedSurvival(d) - massAboveMax_) / massInside_;
}

double ParticleSizeDistribution::quantile(double p) const {
  if (!(p >= 0.0 && p <= 1.0)) {
    std::ostringstream s;
    s << "ParticleSizeDistribution::quantile: probability must lie in [0, 1], got " << p;
    throw std::invalid_argument(s.str());
  }
  if (p == 0.0) return dmin_;
  if (p == 1.0) return dmax_;
  const double q = massBelowMin_ + p * massInside_;
  const double z = q < 0.5 ? sigmaLow_ * normalQuantile(q)
                           : sigmaHigh_ * normalUpperQuantile(massAboveMax_ + (1.0 - p) * massInside_);
  return std::clamp(median_ * std::exp(z), dmin_, dmax_);
}

double ParticleSizeDistribution::pdf(double d) const {
  if (d < dmin_ || d > dmax_) return 0.0;
  const double z = std::log(d / median_);
  const double sigma = z < 0.0 ? sigmaLow_ : sigmaHigh_;
  const double u = z / sigma;
  return std::exp(-0.5 * u * u) / (std::sqrt(2.0 * M_PI) * sigma * d * massInside_);
}

double ParticleSizeDistribution::sample(std::mt19937_64& rng) const { return quantile(uniformUnit(rng)); }

// With z = ln(d/m): integral of (m e^z)^3 phi(z/s)/s dz over [a, b]
//   = m^3 exp(9 s^2 / 2) [Phi(b/s - 3s) - Phi(a/s - 3s)].
double ParticleSizeDistribution::partialThirdMoment(double a, double b, double sigma) const {
  if (b <= a) return 0.0;
  const double m3 = median_ * median_ * median_;
  return m3 * std::exp(4.5 * sigma * sigma) * (normalCdf(b / sigma - 3.0 * sigma) - normalCdf(a / sigma - 3.0 * sigma));
}

double ParticleSizeDistribution::meanVolume() const {
  const double zMin = std::log(dmin_ / median_), zMax = std::log(dmax_ / median_);
  const double third = partialThirdMoment(zMin, std::min(0.0, zMax), sigmaLow_) +
                       partialThirdMoment(std::max(0.0, zMin), zMax, sigmaHigh_);
  return M_PI / 6.0 * third / massInside_;
}

std::vector<double> ParticleSizeDistribution::classEdges(int count) const {
  if (count < 1) throw std::invalid_argument("ParticleSizeDistribution::classEdges: count must be >= 1");
  std::vector<double> edges(count + 1);
  for (int k = 0; k <= count; ++k) edges[k] = dmin_ + (dmax_ - dmin_) * k / count;
  edges.back() = dmax_;
  return edges;
}

int ParticleSizeDistribution::classOf(const std::vector<double>& edges, double d) {
  if (edges.size() < 2 || !(d >= edges.front() && d <= edges.back())) return -1;
  const auto above = std::upper_bound(edges.begin(), edges.end(), d);
  const int k = int(above - edges.begin()) - 1;
  return std::min(k, int(edges.size()) - 2);
}

}  // namespace dpm
