#pragma once
// Layer uniformity (paper, section 2.5.2): the depth-averaged solid volume fraction phi_bar(x, y)
// over the layer's z range (the paper: [0, H]) on an nx x ny grid of cell centres covering the layer region x in
// [layer-x-min, layer-x-max], y in [0, width], and its coefficient of variation cv = sigma / mu.
// Two depth averages: the paper's formula (the 3-D kernel integrated over [0, H], which loses the
// kernel's tail below the substrate) and the mass-conserving one of MercuryDPM's CG<XY> (`xy`).
#include <cstddef>
#include <string>
#include <vector>

#include "Analysis/CoarseGraining.h"
#include "Analysis/Spreading/LayerMetrics.h"
#include "IO/JsonWriter.h"
#include "Kernel/Options.h"
#include "IO/XdmfWriter.h"

namespace dpm {

class Hdf5Writer;

// The CG settings of a run, as options (--cg-width, --cg-cutoff, --cg-grid, --cg-bins).
struct CgSettings {
  double width = 40e-6;  // the paper's w
  double cutoff = 3.0;   // the paper's w_c = 3 w
  int grid = 100;        // grid x grid points (the paper's k = 100 x 100)
  int bins = 50;         // histogram bins of phi_bar on [0, 1]

  void addOptions(Options& o);
  CgKernel kernel() const { return CgKernel{width, cutoff, CgNormalisation::Continuous}; }
};

// Mean, sample standard deviation, cv and histogram of a set of values.
struct UniformityStatistics {
  double mean = 0.0;
  double std = 0.0;  // sqrt(sum (v - mean)^2 / (k - 1))
  double cv = 0.0;   // std / mean; NaN (null in JSON) when the mean is 0
  std::vector<double> histogramCounts;  // `bins` counts on [lo, hi]; values outside go to the end bins
  std::vector<double> histogramEdges;   // bins + 1 edges

  static UniformityStatistics of(const std::vector<double>& values, std::size_t bins, double lo = 0.0,
                                 double hi = 1.0);
};

struct LayerUniformity {
  CgSettings settings;
  std::vector<double> x, y;   // grid coordinates (cell centres)
  std::vector<double> phiBar; // ny x nx, row-major: phiBar[i + nx j] at (x[i], y[j])
  UniformityStatistics statistics;
  std::vector<double> phiBarXY;  // the same grid, mass-conserving (CoarseGraining::planarVolumeFraction)
  UniformityStatistics statisticsXY;

  // All particles contribute (those outside the region through their kernel's tails); periodic
  // directions of `box` are handled by images.
  static LayerUniformity measure(const ParticleStore& p, const PeriodicBox& box, const LayerVolume& layer,
                                 const CgSettings& settings);
  // summary.json: cv, phi_bar_mean, phi_bar_std, cv_xy, phi_bar_xy_mean, phi_bar_xy_std, cg_width,
  // cg_cutoff, cg_grid
  void write(JsonObject& summary) const;
  // run.h5: <group>/phi_bar and phi_bar_xy (ny x nx), x, y, phi_bar_histogram_counts,
  // phi_bar_histogram_edges, phi_bar_xy_histogram_counts, and the attributes cv, phi_bar_mean,
  // phi_bar_std, cv_xy, phi_bar_xy_mean, phi_bar_xy_std, cg_width, cg_cutoff
  void write(Hdf5Writer& h5, const std::string& group = "/layer") const;
  // The maps as an image for writeXdmf (its fields `phi_bar` and `phi_bar_xy` in `group`).
  XdmfImage xdmfImage(const std::string& group = "/layer") const;
};

}  // namespace dpm
