// Particle size distribution, insertion and deletion boundaries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

#include "Boundaries/DeletionBoundary.h"
#include "Boundaries/RandomFill.h"
#include "Boundaries/ParticleSizeDistribution.h"

using namespace dpm;

namespace {
constexpr double um = 1e-6, mm = 1e-3;
constexpr double density = 4430.0;  // Ti-6Al-4V, kg/m^3
const double paperVolume = 0.7 * mm * mm * mm;
constexpr double paperCount = 17169.0;

ParticleSizeDistribution paperPsd() { return ParticleSizeDistribution(24 * um, 37 * um, 56 * um, 12 * um, 79 * um); }
// The paper's second powder (gas atomised), with a stronger truncation.
ParticleSizeDistribution coarsePsd() { return ParticleSizeDistribution(44 * um, 70 * um, 107 * um, 30 * um, 130 * um); }

// Composite Simpson rule with n (even) intervals.
double simpson(const std::function<double(double)>& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(a + k * h);
  return sum * h / 3.0;
}

// Integral over [dmin, dmax], split at the median where the pdf has a kink.
double integrate(const ParticleSizeDistribution& psd, const std::function<double(double)>& f) {
  const double belowMedian = psd.median() * (1.0 - 1e-15);  // pdf takes the lower branch there
  return simpson(f, psd.minDiameter(), belowMedian, 4000) + simpson(f, psd.median(), psd.maxDiameter(), 4000);
}

double volumeOf(double d) { return M_PI / 6.0 * d * d * d; }

// Smallest surface gap over all pairs, relative to the contact distance, with periodic images
// along the periodic axes of box (negative means overlap). O(N^2), fine for a test.
double smallestRelativeGap(const ParticleStore& p, const PeriodicBox& box) {
  double smallest = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      for (std::uint8_t c = 0; c < 27; ++c) {
        if (c != PeriodicBox::noShift && box.shift(c).isZero()) continue;
        const double contact = p.radius[i] + p.radius[j];
        const double distance = (p.position[i] - p.position[j] - box.shift(c)).norm();
        smallest = std::min(smallest, distance / contact - 1.0);
      }
  return smallest;
}

double totalMass(const ParticleStore& p) {
  double m = 0.0;
  for (double x : p.mass) m += x;
  return m;
}
}  // namespace

// --- particle size distribution ---------------------------------------------------------------

TEST(ParticleSizeDistribution, TruncatedQuantilesAreTheGivenOnes) {
  for (const auto& psd : {paperPsd(), coarsePsd()}) {
    EXPECT_NEAR(psd.quantile(0.1) / psd.d10(), 1.0, 1e-9);
    EXPECT_NEAR(psd.quantile(0.5) / psd.d50(), 1.0, 1e-9);
    EXPECT_NEAR(psd.quantile(0.9) / psd.d90(), 1.0, 1e-9);
    EXPECT_NEAR(psd.cdf(psd.d10()), 0.1, 1e-7);
    EXPECT_NEAR(psd.cdf(psd.d50()), 0.5, 5e-7);
    EXPECT_NEAR(psd.cdf(psd.d90()), 0.9, 9e-7);
    EXPECT_EQ(psd.cdf(psd.minDiameter()), 0.0);
    EXPECT_EQ(psd.cdf(psd.maxDiameter()), 1.0);
    EXPECT_EQ(psd.quantile(0.0), psd.minDiameter());
    EXPECT_EQ(psd.quantile(1.0), psd.maxDiameter());
  }
  // The truncation matters: the fitted parameters differ from the untruncated fit.
  const auto psd = paperPsd();
  const double z90 = 1.2815515655446004;
  EXPECT_GT(std::abs(psd.sigmaHigh() - std::log(56.0 / 37.0) / z90), 1e-3);
  EXPECT_GT(std::abs(psd.median() / (37 * um) - 1.0), 1e-3);
}

TEST(ParticleSizeDistribution, QuantileInvertsCdf) {
  for (const auto& psd : {paperPsd(), coarsePsd()}) {
    double worstDiameter = 0.0, worstProbability = 0.0;
    for (int k = 0; k <= 1000; ++k) {
      const double d = psd.minDiameter() + (psd.maxDiameter() - psd.minDiameter()) * k / 1000.0;
      worstDiameter = std::max(worstDiameter, std::abs(psd.quantile(psd.cdf(d)) / d - 1.0));
      const double p = k / 1000.0;
      worstProbability = std::max(worstProbability, std::abs(psd.cdf(psd.quantile(p)) - p));
    }
    EXPECT_LT(worstDiameter, 1e-9);
    EXPECT_LT(worstProbability, 1e-12);
  }
}

TEST(ParticleSizeDistribution, PdfIntegratesToOneAndGivesTheMeanVolume) {
  for (const auto& psd : {paperPsd(), coarsePsd()}) {
    EXPECT_NEAR(integrate(psd, [&](double d) { return psd.pdf(d); }), 1.0, 1e-10);
    EXPECT_NEAR(simpson([&](double d) { return psd.pdf(d); }, psd.minDiameter(), psd.d10(), 4000), 0.1, 1e-9);
    const double meanVolume = integrate(psd, [&](double d) { return volumeOf(d) * psd.pdf(d); });
    EXPECT_NEAR(psd.meanVolume() / meanVolume, 1.0, 1e-10);
    // pdf is the derivative of cdf.
    const double d = 0.8 * psd.d90(), h = 1e-4 * d;
    EXPECT_NEAR((psd.cdf(d + h) - psd.cdf(d - h)) / (2 * h) / psd.pdf(d), 1.0, 1e-6);
    EXPECT_EQ(psd.pdf(0.99 * psd.minDiameter()), 0.0);
    EXPECT_EQ(psd.pdf(1.01 * psd.maxDiameter()), 0.0);
  }
}

TEST(ParticleSizeDistribution, SamplesReproduceTheQuantiles) {
  const auto psd = paperPsd();
  std::mt19937_64 rng(2024);
  std::vector<double> d(200000);
  for (double& x : d) x = psd.sample(rng);
  EXPECT_GE(*std::min_element(d.begin(), d.end()), psd.minDiameter());
  EXPECT_LE(*std::max_element(d.begin(), d.end()), psd.maxDiameter());
  std::sort(d.begin(), d.end());
  const double d10 = d[d.size() / 10], d50 = d[d.size() / 2], d90 = d[d.size() * 9 / 10];
  std::printf("sampled D10/D50/D90 = %.3f / %.3f / %.3f um (200000 samples)\n", d10 / um, d50 / um, d90 / um);
  EXPECT_NEAR(d10 / (24 * um), 1.0, 0.02);
  EXPECT_NEAR(d50 / (37 * um), 1.0, 0.02);
  EXPECT_NEAR(d90 / (56 * um), 1.0, 0.02);
}

TEST(ParticleSizeDistribution, PaperParticleCountForTheHeapVolume) {
  const auto psd = paperPsd();
  const double expected = paperVolume / psd.meanVolume();
  std::mt19937_64 rng(7);
  double volume = 0.0;
  std::size_t sampled = 0;
  while (volume < paperVolume) {
    volume += volumeOf(psd.sample(rng));
    ++sampled;
  }
  std::printf("particles for 0.7 mm^3: %.1f from meanVolume, %zu sampled (paper: 17169)\n", expected, sampled);
  EXPECT_NEAR(expected / paperCount, 1.0, 0.05);
  EXPECT_NEAR(sampled / paperCount, 1.0, 0.05);
  EXPECT_NEAR(sampled / expected, 1.0, 0.03);  // ~ 3 sigma of the sampling noise
}

TEST(ParticleSizeDistribution, SameSeedSameSamples) {
  const auto psd = paperPsd();
  std::mt19937_64 a(42), b(42), c(43);
  int differing = 0;
  for (int k = 0; k < 1000; ++k) {
    const double x = psd.sample(a), y = psd.sample(b), z = psd.sample(c);
    EXPECT_EQ(x, y);
    differing += x != z;
  }
  EXPECT_GT(differing, 990);
  // The uniform uses the top 53 bits of the engine output.
  std::mt19937_64 e(42), f(42);
  EXPECT_EQ(uniformUnit(e), double(f() >> 11) / 9007199254740992.0);
}

TEST(ParticleSizeDistribution, BadInputThrows) {
  EXPECT_THROW(ParticleSizeDistribution(37 * um, 24 * um, 56 * um, 12 * um, 79 * um), std::invalid_argument);
  EXPECT_THROW(ParticleSizeDistribution(24 * um, 37 * um, 56 * um, 25 * um, 79 * um), std::invalid_argument);
  EXPECT_THROW(ParticleSizeDistribution(24 * um, 37 * um, 56 * um, 12 * um, 50 * um), std::invalid_argument);
  EXPECT_THROW(ParticleSizeDistribution(24 * um, 37 * um, 37 * um, 12 * um, 79 * um), std::invalid_argument);
  EXPECT_THROW(ParticleSizeDistribution(24 * um, 37 * um, 56 * um, 0.0, 79 * um), std::invalid_argument);
  EXPECT_THROW(ParticleSizeDistribution(24 * um, 37 * um, 56 * um, 12 * um, NAN), std::invalid_argument);
  try {
    ParticleSizeDistribution(37 * um, 24 * um, 56 * um, 12 * um, 79 * um);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dmin < D10 < D50 < D90 < dmax"), std::string::npos) << e.what();
  }
  const auto psd = paperPsd();
  EXPECT_THROW(psd.quantile(-0.1), std::invalid_argument);
  EXPECT_THROW(psd.quantile(1.1), std::invalid_argument);
  EXPECT_THROW(psd.quantile(NAN), std::invalid_argument);
  EXPECT_THROW(psd.classEdges(0), std::invalid_argument);
}

TEST(ParticleSizeDistribution, SizeClasses) {
  const auto psd = paperPsd();
  const auto edges = psd.classEdges(67);
  ASSERT_EQ(edges.size(), 68u);
  EXPECT_EQ(edges.front(), 12 * um);
  EXPECT_EQ(edges.back(), 79 * um);
  EXPECT_NEAR(edges[1] - edges[0], 1 * um, 1e-18);
  EXPECT_EQ(ParticleSizeDistribution::classOf(edges, 11.9 * um), -1);
  EXPECT_EQ(ParticleSizeDistribution::classOf(edges, 79.1 * um), -1);
  EXPECT_EQ(ParticleSizeDistribution::classOf(edges, 12 * um), 0);
  EXPECT_EQ(ParticleSizeDistribution::classOf(edges, 12.5 * um), 0);
  EXPECT_EQ(ParticleSizeDistribution::classOf(edges, edges[1]), 1);
  EXPECT_EQ(ParticleSizeDistribution::classOf(edges, 37.5 * um), 25);
  EXPECT_EQ(ParticleSizeDistribution::classOf(edges, 79 * um), 66);
}

// --- insertion ---------------------------------------------------------------------------------

namespace {
struct PeriodicScene {
  PeriodicBox box;
  ParticleStore p;
  FillResult result;
  Vec3 lo = Vec3(0, 0, 0), hi = Vec3(1 * mm, 0.5 * mm, 1 * mm);
  double target = 0.1 * mm * mm * mm;
  explicit PeriodicScene(std::uint64_t seed, int attempts = 200) {
    box.setPeriodic(1, 0.0, 0.5 * mm);
    std::mt19937_64 rng(seed);
    result = RandomFill::fill(p, box, paperPsd(), lo, hi, target, density, 3, rng, attempts);
  }
};
}  // namespace

TEST(RandomFill, FillsAPeriodicBoxWithoutOverlap) {
  const PeriodicScene s(11);
  const ParticleStore& p = s.p;
  const double largest = volumeOf(79 * um);
  std::printf("inserted %zu particles, volume %.6f of the target, solid fraction %.3f, box height %.3f mm\n",
              s.result.inserted, s.result.volume / s.target, s.result.volume / (0.5 * mm * mm * s.result.hi.z()),
              s.result.hi.z() / mm);
  ASSERT_EQ(s.result.inserted, p.size());
  EXPECT_GT(p.size(), 2000u);
  EXPECT_LE(std::abs(s.result.volume - s.target), largest);
  // Placed largest first, the 0.1 mm^3 fit into the 0.5 mm^3 box without growing it (placed in
  // random order, the largest found no room beyond ~15 % solid fraction and the box grew).
  EXPECT_EQ(s.result.hi.z(), 1 * mm);
  EXPECT_EQ(s.result.hi.x(), 1 * mm);
  EXPECT_EQ(s.result.hi.y(), 0.5 * mm);
  double volume = 0.0, mass = 0.0;
  int acrossY = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    const Vec3& x = p.position[i];
    EXPECT_TRUE(x.x() >= r && x.x() <= 1 * mm - r && x.z() >= r && x.z() <= s.result.hi.z() - r) << i;
    EXPECT_TRUE(x.y() >= 0.0 && x.y() < 0.5 * mm) << i;
    EXPECT_TRUE(p.velocity[i].isZero() && p.angularVelocity[i].isZero());
    EXPECT_EQ(p.species[i], 3u);
    EXPECT_GE(2 * r, 12 * um);
    EXPECT_LE(2 * r, 79 * um);
    acrossY += x.y() < r || x.y() > 0.5 * mm - r;
    volume += p.volume(i);
    mass += p.mass[i];
  }
  EXPECT_GT(acrossY, 50);  // the full periodic width is used
  EXPECT_EQ(volume, s.result.volume);
  EXPECT_EQ(mass, s.result.mass);
  EXPECT_NEAR(s.result.mass / (density * s.result.volume), 1.0, 1e-12);
  EXPECT_GE(smallestRelativeGap(p, s.box), -1e-12);
}

// With enough tries the 20% solid fraction fits without growth: the grid rejects no free spot
// that a brute-force search would find often enough to matter.
TEST(RandomFill, EnoughAttemptsNeedNoGrowth) {
  const PeriodicScene s(11, 100000);
  std::printf("with 1e5 tries: %zu particles, volume %.6f of the target, box height %.3f mm\n", s.result.inserted,
              s.result.volume / s.target, s.result.hi.z() / mm);
  EXPECT_EQ(s.result.hi.z(), 1 * mm);
  EXPECT_LE(std::abs(s.result.volume - s.target), volumeOf(79 * um));
  EXPECT_GE(smallestRelativeGap(s.p, s.box), -1e-12);
}

TEST(RandomFill, SameSeedSameParticles) {
  const PeriodicScene a(5), b(5), c(6);
  ASSERT_EQ(a.p.size(), b.p.size());
  for (std::size_t i = 0; i < a.p.size(); ++i) {
    EXPECT_EQ(a.p.position[i], b.p.position[i]);
    EXPECT_EQ(a.p.radius[i], b.p.radius[i]);
  }
  EXPECT_NE(a.p.position[0], c.p.position[0]);
}

TEST(RandomFill, GrowsTheBoxWhenFullAndAvoidsExistingParticles) {
  PeriodicBox box;  // no periodic axis
  ParticleStore p;
  // Existing particles, one larger than dmax, inside and across the insertion box.
  p.add(Vec3(0.2 * mm, 0.2 * mm, 0.05 * mm), Vec3::Zero(), 0.1 * mm, density, 0);
  p.add(Vec3(-0.02 * mm, 0.1 * mm, 0.05 * mm), Vec3::Zero(), 0.04 * mm, density, 0);
  const double existingMass = totalMass(p);
  const Vec3 lo(0, 0, 0), hi(0.4 * mm, 0.4 * mm, 0.1 * mm);
  const double target = 0.04 * mm * mm * mm;  // 2.5 times the box volume
  std::mt19937_64 rng(3);
  const FillResult r = RandomFill::fill(p, box, paperPsd(), lo, hi, target, density, 1, rng, 50);
  std::printf("grown box: height %.4f mm for %zu particles\n", r.hi.z() / mm, r.inserted);
  EXPECT_GT(r.hi.z(), 0.3 * mm);
  EXPECT_EQ(r.hi.x(), hi.x());
  EXPECT_EQ(r.hi.y(), hi.y());
  EXPECT_EQ(p.size(), r.inserted + 2);
  EXPECT_LE(std::abs(r.volume - target), volumeOf(79 * um));
  EXPECT_NEAR((totalMass(p) - existingMass) / r.mass, 1.0, 1e-12);
  for (std::size_t i = 2; i < p.size(); ++i) {
    const double rad = p.radius[i];
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(p.position[i][a], lo[a] + rad);
      EXPECT_LE(p.position[i][a], r.hi[a] - rad);
    }
  }
  EXPECT_GE(smallestRelativeGap(p, box), -1e-12);
}

TEST(RandomFill, PaperHeap) {
  PeriodicBox box;
  box.setPeriodic(1, 0.0, 1 * mm);
  ParticleStore p;
  std::mt19937_64 rng(1);
  const FillResult r = RandomFill::fill(p, box, paperPsd(), Vec3(0.5 * mm, 0, 0),
                                                    Vec3(2.5 * mm, 1 * mm, 0.5 * mm), paperVolume, density, 0, rng);
  std::printf("paper heap: %zu particles, volume %.6f of 0.7 mm^3, height %.3f mm\n", r.inserted, r.volume / paperVolume,
              r.hi.z() / mm);
  EXPECT_NEAR(r.inserted / paperCount, 1.0, 0.05);
  EXPECT_LE(std::abs(r.volume - paperVolume), volumeOf(79 * um));
  EXPECT_GT(r.hi.z(), 0.5 * mm);  // 0.7 mm^3 does not fit in 1 mm^3 by random insertion
}

TEST(RandomFill, BadInputThrows) {
  PeriodicBox box;
  ParticleStore p;
  std::mt19937_64 rng(1);
  const auto psd = paperPsd();
  const Vec3 lo(0, 0, 0);
  EXPECT_THROW(RandomFill::fill(p, box, psd, lo, Vec3(50 * um, 1 * mm, 1 * mm), 1e-12, density, 0, rng),
               std::invalid_argument);
  EXPECT_THROW(RandomFill::fill(p, box, psd, lo, Vec3(1 * mm, 1 * mm, 0), 1e-12, density, 0, rng),
               std::invalid_argument);
  EXPECT_THROW(RandomFill::fill(p, box, psd, lo, Vec3(1 * mm, 1 * mm, 1 * mm), 1e-12, 0.0, 0, rng),
               std::invalid_argument);
  EXPECT_EQ(p.size(), 0u);
  EXPECT_EQ(RandomFill::fill(p, box, psd, lo, Vec3(1 * mm, 1 * mm, 1 * mm), 0.0, density, 0, rng).inserted, 0u);
}

// --- deletion ----------------------------------------------------------------------------------

TEST(DeletionBoundary, CollectsParticlesPastThePlaneAndConservesMass) {
  PeriodicScene s(17);
  ParticleStore& p = s.p;
  DeletionBoundary deletion(Vec3(2.0, 0.0, 1.0), Vec3(0.6 * mm, 0.0, 0.5 * mm));  // tilted, not unit length
  std::vector<std::uint32_t> expected;
  double expectedMass = 0.0;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    if (2.0 * (p.position[i].x() - 0.6 * mm) + (p.position[i].z() - 0.5 * mm) > 0.0) {
      expected.push_back(i);
      expectedMass += p.mass[i];
    }
  const std::vector<std::uint32_t> slots = deletion.collect(p);
  ASSERT_EQ(slots, expected);
  ASSERT_GT(slots.size(), 200u);
  EXPECT_EQ(deletion.count(), slots.size());
  EXPECT_EQ(deletion.mass(), expectedMass);
  ASSERT_EQ(deletion.diameters().size(), slots.size());
  for (std::size_t k = 0; k < slots.size(); ++k) EXPECT_EQ(deletion.diameters()[k], 2.0 * p.radius[slots[k]]);

  // Remove them as the Kernel does, then nothing is left past the plane.
  std::vector<std::uint32_t> keep;
  for (std::uint32_t i = 0, k = 0; i < p.size(); ++i) {
    if (k < slots.size() && slots[k] == i) {
      ++k;
      continue;
    }
    keep.push_back(i);
  }
  p.permute(keep);
  EXPECT_EQ(p.size() + deletion.count(), s.result.inserted);
  EXPECT_NEAR((totalMass(p) + deletion.mass()) / s.result.mass, 1.0, 1e-12);
  EXPECT_TRUE(deletion.collect(p).empty());
  EXPECT_EQ(deletion.count(), slots.size());
  EXPECT_EQ(deletion.mass(), expectedMass);

  // A second plane accumulates over calls.
  DeletionBoundary top(Vec3(0, 0, 1), Vec3(0, 0, 0.9 * mm));
  const bool zeroWasAbove = p.position[0].z() > 0.9 * mm;
  const std::size_t first = top.collect(p).size();
  p.position[0].z() = 0.95 * mm;
  const std::vector<std::uint32_t> second = top.collect(p);
  ASSERT_FALSE(second.empty());
  EXPECT_EQ(second.front(), 0u);
  EXPECT_EQ(second.size(), first + (zeroWasAbove ? 0 : 1));
  EXPECT_EQ(top.count(), first + second.size());
  EXPECT_THROW(DeletionBoundary(Vec3::Zero(), Vec3::Zero()), std::invalid_argument);
}
