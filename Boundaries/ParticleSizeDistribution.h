#pragma once
// Number-based particle size distribution: a split log-normal (median m; sigma_low below m,
// sigma_high above m, both in ln d) truncated to [dmin, dmax]. The three parameters are fitted so
// that the TRUNCATED distribution has exactly the given D10, D50, D90.
//
// Untruncated:  G(d) = Phi(ln(d/m) / sigma),  sigma = sigma_low for d < m, sigma_high otherwise.
// Truncated:    F(d) = (G(d) - G(dmin)) / (G(dmax) - G(dmin)) on [dmin, dmax].
// The density jumps at m (by the ratio sigma_high / sigma_low): the price of m being the median.
#include <cstdint>
#include <random>
#include <vector>

namespace dpm {

// Uniform number in [0, 1) from the top 53 bits of one engine output: the same on any platform
// (std::uniform_real_distribution is implementation-defined).
inline double uniformUnit(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

class ParticleSizeDistribution {
 public:
  // Throws std::invalid_argument unless 0 < dmin < d10 < d50 < d90 < dmax, or if no split
  // log-normal truncated to [dmin, dmax] has these quantiles.
  ParticleSizeDistribution(double d10, double d50, double d90, double dmin, double dmax);
  // The paper's Ti-6Al-4V powder: D10/D50/D90 = 24/37/56 um, clipped to [12, 79] um.
  static ParticleSizeDistribution paperTi6Al4V() { return {24e-6, 37e-6, 56e-6, 12e-6, 79e-6}; }

  // Number fraction of particles smaller than d (0 below dmin, 1 above dmax).
  double cdf(double d) const;
  // Diameter below which a number fraction p lies; p in [0, 1], else std::invalid_argument.
  double quantile(double p) const;
  // Number density per unit diameter (0 outside [dmin, dmax]).
  double pdf(double d) const;
  // One diameter by inverse transform of uniformUnit(rng): one engine call per sample.
  double sample(std::mt19937_64& rng) const;
  // Mean particle volume, E[pi d^3 / 6] over the truncated distribution (closed form).
  double meanVolume() const;

  double d10() const { return d10_; }
  double d50() const { return d50_; }
  double d90() const { return d90_; }
  double minDiameter() const { return dmin_; }
  double maxDiameter() const { return dmax_; }
  // Fitted parameters of the untruncated split log-normal.
  double median() const { return median_; }
  double sigmaLow() const { return sigmaLow_; }
  double sigmaHigh() const { return sigmaHigh_; }

  // count + 1 equally spaced edges from dmin to dmax (count >= 1).
  std::vector<double> classEdges(int count) const;
  // Index of the class [edges[k], edges[k+1]) holding d (the last class includes its upper edge);
  // -1 outside [edges.front(), edges.back()].
  static int classOf(const std::vector<double>& edges, double d);

 private:
  void fit();
  double untruncatedCdf(double d) const;       // G(d)
  double untruncatedSurvival(double d) const;  // 1 - G(d), accurate in the upper tail
  // Integral of d^3 g(d) over ln(d/m) in [a, b] on one side of the median (width sigma).
  double partialThirdMoment(double a, double b, double sigma) const;

  double d10_, d50_, d90_, dmin_, dmax_;
  double median_ = 0.0, sigmaLow_ = 0.0, sigmaHigh_ = 0.0;
  double massBelowMin_ = 0.0;  // G(dmin)
  double massAboveMax_ = 0.0;  // 1 - G(dmax)
  double massInside_ = 1.0;    // G(dmax) - G(dmin)
};

}  // namespace dpm
