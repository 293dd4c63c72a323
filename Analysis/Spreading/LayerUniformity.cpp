#include "Analysis/Spreading/LayerUniformity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "IO/Hdf5Writer.h"

namespace dpm {

void CgSettings::addOptions(Options& o) {
  o.add("cg-width", width, "m", "coarse-graining kernel width w (Gaussian standard deviation)", Range::above(0.0));
  o.add("cg-cutoff", cutoff, "-", "coarse-graining cut-off c: the kernel is zero beyond c*w", Range::above(0.0));
  o.add("cg-grid", grid, "points per side of the grid of phi_bar over the layer (grid x grid)",
        Range::between(1, 10000));
  o.add("cg-bins", bins, "histogram bins of phi_bar on [0, 1]", Range::between(1, 100000));
}

namespace {
// Neumaier's compensated sum of f(v): the mean of 10^4 equal values comes out exact.
template <class F>
double compensatedSum(const std::vector<double>& values, F f) {
  double sum = 0.0, carry = 0.0;
  for (double v : values) {
    const double x = f(v), t = sum + x;
    carry += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  return sum + carry;
}
}  // namespace

UniformityStatistics UniformityStatistics::of(const std::vector<double>& values, std::size_t bins, double lo,
                                              double hi) {
  if (values.size() < 2) throw std::invalid_argument("UniformityStatistics: needs at least 2 values");
  if (bins == 0 || !(hi > lo)) throw std::invalid_argument("UniformityStatistics: needs bins > 0 and hi > lo");
  UniformityStatistics s;
  const double k = double(values.size());
  s.mean = compensatedSum(values, [](double v) { return v; }) / k;
  const double squares = compensatedSum(values, [&](double v) { return (v - s.mean) * (v - s.mean); });
  // The paper's equation for sigma omits the square root (it would be the variance); the standard
  // deviation, and so cv = sigma / mu, needs it.
  s.std = std::sqrt(squares / (k - 1.0));
  s.cv = s.mean > 0.0 ? s.std / s.mean : std::numeric_limits<double>::quiet_NaN();
  s.histogramCounts.assign(bins, 0.0);
  s.histogramEdges.resize(bins + 1);
  for (std::size_t b = 0; b <= bins; ++b) s.histogramEdges[b] = lo + (hi - lo) * double(b) / double(bins);
  for (double v : values) {
    const long long b = (long long)std::floor((v - lo) / (hi - lo) * double(bins));
    s.histogramCounts[std::size_t(std::clamp(b, 0LL, (long long)bins - 1))] += 1.0;
  }
  return s;
}

LayerUniformity LayerUniformity::measure(const ParticleStore& p, const PeriodicBox& box, const LayerVolume& layer,
                                         const CgSettings& settings) {
  if (!(layer.xMax > layer.xMin) || !(layer.width > 0.0) || !(layer.height > 0.0))
    throw std::invalid_argument("LayerUniformity: the layer region is empty");
  const std::size_t n = std::size_t(settings.grid);
  const CgGrid grid{Vec3(layer.xMin, 0.0, layer.zBottom), Vec3(layer.xMax, layer.width, layer.zTop()), {n, n, 1}};
  LayerUniformity u;
  u.settings = settings;
  u.x = grid.coordinates(0);
  u.y = grid.coordinates(1);
  const CoarseGraining cg(settings.kernel(), box);
  u.phiBar = cg.depthAveragedVolumeFraction(p, grid);
  u.statistics = UniformityStatistics::of(u.phiBar, std::size_t(settings.bins));
  u.phiBarXY = cg.planarVolumeFraction(p, grid);
  u.statisticsXY = UniformityStatistics::of(u.phiBarXY, std::size_t(settings.bins));
  return u;
}

void LayerUniformity::write(JsonObject& j) const {
  j.set("cv", statistics.cv);
  j.set("phi_bar_mean", statistics.mean);
  j.set("phi_bar_std", statistics.std);
  j.set("cv_xy", statisticsXY.cv);
  j.set("phi_bar_xy_mean", statisticsXY.mean);
  j.set("phi_bar_xy_std", statisticsXY.std);
  j.set("cg_width", settings.width);
  j.set("cg_cutoff", settings.cutoff);
  j.set("cg_grid", settings.grid);
}

void LayerUniformity::write(Hdf5Writer& h5, const std::string& group) const {
  h5.writeArray(group + "/phi_bar", phiBar, {hsize_t(y.size()), hsize_t(x.size())});
  h5.writeArray(group + "/phi_bar_xy", phiBarXY, {hsize_t(y.size()), hsize_t(x.size())});
  h5.writeArray(group + "/x", x, {hsize_t(x.size())});
  h5.writeArray(group + "/y", y, {hsize_t(y.size())});
  h5.writeArray(group + "/phi_bar_histogram_counts", statistics.histogramCounts,
                {hsize_t(statistics.histogramCounts.size())});
  h5.writeArray(group + "/phi_bar_histogram_edges", statistics.histogramEdges,
                {hsize_t(statistics.histogramEdges.size())});
  h5.writeArray(group + "/phi_bar_xy_histogram_counts", statisticsXY.histogramCounts,
                {hsize_t(statisticsXY.histogramCounts.size())});
  h5.setAttribute(group, "cv", statistics.cv);
  h5.setAttribute(group, "phi_bar_mean", statistics.mean);
  h5.setAttribute(group, "phi_bar_std", statistics.std);
  h5.setAttribute(group, "cv_xy", statisticsXY.cv);
  h5.setAttribute(group, "phi_bar_xy_mean", statisticsXY.mean);
  h5.setAttribute(group, "phi_bar_xy_std", statisticsXY.std);
  h5.setAttribute(group, "cg_width", settings.width);
  h5.setAttribute(group, "cg_cutoff", settings.cutoff);
}

XdmfImage LayerUniformity::xdmfImage(const std::string& group) const {
  XdmfImage image;
  image.name = "phi_bar";
  image.group = group;
  image.nx = x.size();
  image.ny = y.size();
  image.x0 = x.front();
  image.y0 = y.front();
  image.dx = x.size() > 1 ? x[1] - x[0] : 1.0;
  image.dy = y.size() > 1 ? y[1] - y[0] : 1.0;
  image.fields = {"phi_bar", "phi_bar_xy"};
  return image;
}

}  // namespace dpm
