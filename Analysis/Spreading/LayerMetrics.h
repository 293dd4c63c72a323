#pragma once
// What a spread layer is judged by (paper, section 2.5.1): the mass fraction MF of the layer
// volume, and which particle sizes stayed on the plate.
#include <cstdint>
#include <vector>

#include "IO/JsonWriter.h"
#include "Base/ParticleStore.h"

namespace dpm {

// The layer volume: x in [xMin, xMax], the whole periodic width in y, z in [zBottom, zBottom +
// height] (the paper's layer: z in [0, gap]; a later layer of a multi-layer bed lies higher).
// A particle belongs to the layer when its centre is inside.
struct LayerVolume {
  double xMin, xMax, width, height;
  double zBottom = 0.0;
  double zTop() const { return zBottom + height; }
  double volume() const { return (xMax - xMin) * width * height; }
  bool contains(const Vec3& x) const {
    return x.x() >= xMin && x.x() <= xMax && x.z() >= zBottom && x.z() <= zTop();
  }
};

struct LayerMetrics {
  double massFraction = 0.0;  // MF = m_SL / (rho V_layer), i.e. with the theoretical VF = 100 %
  double layerMass = 0.0;     // m_SL
  double fullLayerMass = 0.0; // rho V_layer
  std::size_t layerParticles = 0;
  std::size_t retainedParticles = 0;  // still on the plate (not deleted), anywhere
  double retainedMass = 0.0;
  std::vector<double> classEdges;                 // diameter classes
  std::vector<std::size_t> insertedByClass, retainedByClass, layerByClass;
  std::vector<double> retainedFractionByClass;    // not dragged off the plate (the paper's Fig. 13)
  std::vector<double> layerFractionByClass;       // centre inside the layer volume

  // `insertedDiameters`: every particle inserted in the run (retained and deleted).
  static LayerMetrics measure(const ParticleStore& p, const LayerVolume& layer, double density,
                              const std::vector<double>& classEdges, const std::vector<double>& insertedDiameters);
  void write(JsonObject& summary) const;
};

}  // namespace dpm
