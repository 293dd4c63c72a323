// Layer uniformity: cv of known fields (closed forms), the histogram, and the layer measurement on
// a lattice layer and on an empty plate.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <string>

#include "Analysis/Spreading/LayerUniformity.h"
#include "IO/Hdf5Writer.h"

namespace dpm {
namespace {

constexpr double pi = 3.14159265358979323846;

TEST(UniformityStatistics, UniformFieldHasZeroCv) {
  const std::vector<double> field(100 * 100, 0.37);
  const UniformityStatistics s = UniformityStatistics::of(field, 50);
  EXPECT_EQ(s.mean, 0.37);  // compensated sums: exact
  EXPECT_EQ(s.std, 0.0);
  EXPECT_EQ(s.cv, 0.0);
  ASSERT_EQ(s.histogramCounts.size(), 50u);
  ASSERT_EQ(s.histogramEdges.size(), 51u);
  EXPECT_DOUBLE_EQ(s.histogramEdges[18], 0.36);
  EXPECT_EQ(s.histogramCounts[18], 10000.0);  // 0.37 lies in [0.36, 0.38)
}

// A fraction f of the k points at value a, the rest at b:
//   mean = f a + (1 - f) b,  sigma^2 = k/(k - 1) f (1 - f) (a - b)^2  (sample standard deviation).
TEST(UniformityStatistics, TwoValuedFieldMatchesClosedForm) {
  const std::size_t k = 100 * 100, high = 3000;
  const double a = 0.6, b = 0.2, f = double(high) / double(k);
  std::vector<double> field(k, b);
  for (std::size_t i = 0; i < high; ++i) field[(7 * i) % k] = a;  // scattered, 7 and k coprime
  const UniformityStatistics s = UniformityStatistics::of(field, 50);
  const double mean = f * a + (1 - f) * b;
  const double sigma = std::sqrt(double(k) / double(k - 1) * f * (1 - f)) * (a - b);
  EXPECT_NEAR(s.mean, mean, 1e-14);
  EXPECT_NEAR(s.std, sigma, 1e-14);
  EXPECT_NEAR(s.cv, sigma / mean, 1e-13);
  EXPECT_NEAR(s.cv, 0.5728506, 1e-7);  // sqrt(10000/9999 * 0.21) * 0.4 / 0.32
  // Without the square root (the paper's printed formula) this would be sigma^2 / mean = 0.105.
  EXPECT_GT(std::abs(s.cv - sigma * sigma / mean), 0.4);
  EXPECT_EQ(s.histogramCounts[30], double(high));     // 0.6 in [0.6, 0.62)
  EXPECT_EQ(s.histogramCounts[10], double(k - high)); // 0.2 in [0.2, 0.22)
}

TEST(UniformityStatistics, EmptyLayerHasUndefinedCvAndOutliersGoToTheEndBins) {
  const UniformityStatistics empty = UniformityStatistics::of(std::vector<double>(100, 0.0), 10);
  EXPECT_TRUE(std::isnan(empty.cv));
  EXPECT_EQ(empty.mean, 0.0);
  JsonObject j;
  j.set("cv", empty.cv);
  EXPECT_EQ(j.str(0), "{\"cv\":null}");
  const UniformityStatistics s = UniformityStatistics::of({-0.1, 1.0, 1.3, 0.5}, 10);
  EXPECT_EQ(s.histogramCounts[0], 1.0);
  EXPECT_EQ(s.histogramCounts[9], 2.0);
  EXPECT_EQ(s.histogramCounts[5], 1.0);
  EXPECT_THROW(UniformityStatistics::of({1.0}, 10), std::invalid_argument);
}

// 30 x 10 x 5 particles of diameter a on a simple cubic lattice of spacing a, from the origin.
ParticleStore latticeLayer(double a) {
  ParticleStore p;
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 30; ++i) p.add(Vec3(i + 0.5, j + 0.5, k + 0.5) * a, Vec3::Zero(), 0.5 * a, 4430.0, 0);
  return p;
}

// A layer of a lattice periodic in x, y and z (z-period = H): phi_bar = pi/6 and cv ~ 0; one
// missing column of particles makes a hole that raises cv.
TEST(LayerUniformity, LatticeLayerIsUniformAndAHoleShows) {
  const double a = 20e-6, H = 5 * a, width = 10 * a, length = 30 * a;
  const ParticleStore p = latticeLayer(a);
  PeriodicBox box;
  box.setPeriodic(0, 0.0, length);
  box.setPeriodic(1, 0.0, width);
  box.setPeriodic(2, 0.0, H);
  CgSettings settings;
  settings.width = a;
  const LayerVolume layer{0.0, length, width, H};
  const LayerUniformity u = LayerUniformity::measure(p, box, layer, settings);
  ASSERT_EQ(u.phiBar.size(), 100u * 100u);
  EXPECT_NEAR(u.statistics.mean, pi / 6.0, 1e-3 * pi / 6.0);
  EXPECT_LT(u.statistics.cv, 5e-3);
  EXPECT_NEAR(u.x.front(), length / 200.0, 1e-18);  // cell centres
  EXPECT_NEAR(u.y.back(), width - width / 200.0, 1e-18);

  ParticleStore holed;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    if (!(x.x() > 10 * a && x.x() < 16 * a && x.y() > 3 * a && x.y() < 7 * a)) holed.add(x, Vec3::Zero(), 0.5 * a, 4430.0, 0);
  }
  const LayerUniformity h = LayerUniformity::measure(holed, box, layer, settings);
  EXPECT_GT(h.statistics.cv, 0.1);
  EXPECT_NEAR(h.statistics.mean, pi / 6.0 * double(holed.size()) / double(p.size()), 2e-3);
}

// A layer resting on the substrate (a lattice not periodic in z): the paper's phi_bar loses the
// kernel's tail below z = 0 and above H, the mass-conserving phi_bar_xy keeps it: its mean is the
// layer's solid fraction pi/6.
TEST(LayerUniformity, MassConservingAverageOfALayerOnTheSubstrate) {
  const double a = 20e-6, H = 5 * a, width = 10 * a, length = 30 * a;
  const ParticleStore p = latticeLayer(a);
  PeriodicBox box;
  box.setPeriodic(0, 0.0, length);
  box.setPeriodic(1, 0.0, width);
  CgSettings settings;
  settings.width = 2 * a;
  const LayerUniformity u = LayerUniformity::measure(p, box, LayerVolume{0.0, length, width, H}, settings);
  EXPECT_NEAR(u.statisticsXY.mean, pi / 6.0, 1e-3 * pi / 6.0);
  EXPECT_LT(u.statisticsXY.cv, 5e-3);
  EXPECT_LT(u.statistics.mean, 0.85 * pi / 6.0);  // measured about 0.72 of pi/6
}

TEST(LayerUniformity, WritesSummaryAndHdf5) {
  ParticleStore p;
  p.add(Vec3(0.5e-3, 0.1e-3, 20e-6), Vec3::Zero(), 20e-6, 4430.0, 0);
  PeriodicBox box;
  box.setPeriodic(1, 0.0, 0.2e-3);
  CgSettings settings;
  settings.grid = 20;
  const LayerUniformity u = LayerUniformity::measure(p, box, LayerVolume{0.2e-3, 0.8e-3, 0.2e-3, 100e-6}, settings);
  JsonObject j;
  u.write(j);
  EXPECT_TRUE(j.has("cv") && j.has("phi_bar_mean") && j.has("phi_bar_std"));
  EXPECT_TRUE(j.has("cv_xy") && j.has("phi_bar_xy_mean") && j.has("phi_bar_xy_std"));
  const std::string path = ::testing::TempDir() + "dpm_uniformity_" + std::to_string(::getpid()) + ".h5";
  {
    Hdf5Writer h5(path);
    u.write(h5);
    h5.close();
  }
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  auto dims = [&](const char* name) {
    const hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
    const hid_t s = H5Dget_space(d);
    hsize_t n[2] = {0, 0};
    const int rank = H5Sget_simple_extent_dims(s, n, nullptr);
    H5Sclose(s);
    H5Dclose(d);
    return std::vector<hsize_t>(n, n + rank);
  };
  EXPECT_EQ(dims("/layer/phi_bar"), (std::vector<hsize_t>{20, 20}));
  EXPECT_EQ(dims("/layer/phi_bar_xy"), (std::vector<hsize_t>{20, 20}));
  EXPECT_EQ(dims("/layer/x"), (std::vector<hsize_t>{20}));
  EXPECT_EQ(dims("/layer/phi_bar_histogram_counts"), (std::vector<hsize_t>{50}));
  EXPECT_EQ(dims("/layer/phi_bar_histogram_edges"), (std::vector<hsize_t>{51}));
  double cv = 0.0;
  const hid_t attribute = H5Aopen_by_name(file, "/layer", "cv", H5P_DEFAULT, H5P_DEFAULT);
  H5Aread(attribute, H5T_NATIVE_DOUBLE, &cv);
  H5Aclose(attribute);
  H5Fclose(file);
  std::remove(path.c_str());
  EXPECT_DOUBLE_EQ(cv, u.statistics.cv);
  EXPECT_GT(cv, 1.0);  // one particle on a 0.6 mm strip: very non-uniform
}

}  // namespace
}  // namespace dpm
