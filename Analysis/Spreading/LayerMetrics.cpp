#include "Analysis/Spreading/LayerMetrics.h"

#include <algorithm>

namespace dpm {

namespace {
int classOf(const std::vector<double>& edges, double d) {
  if (edges.size() < 2 || d < edges.front() || d > edges.back()) return -1;
  const auto it = std::upper_bound(edges.begin(), edges.end(), d);
  return std::min(int(it - edges.begin()) - 1, int(edges.size()) - 2);
}
std::vector<double> fractions(const std::vector<std::size_t>& part, const std::vector<std::size_t>& whole) {
  std::vector<double> f(part.size());
  for (std::size_t k = 0; k < part.size(); ++k) f[k] = whole[k] ? double(part[k]) / double(whole[k]) : NAN;
  return f;
}
std::vector<double> asDoubles(const std::vector<std::size_t>& v) { return {v.begin(), v.end()}; }
}  // namespace

LayerMetrics LayerMetrics::measure(const ParticleStore& p, const LayerVolume& layer, double density,
                                   const std::vector<double>& classEdges,
                                   const std::vector<double>& insertedDiameters) {
  LayerMetrics m;
  m.classEdges = classEdges;
  const std::size_t classes = classEdges.size() > 1 ? classEdges.size() - 1 : 0;
  m.insertedByClass.assign(classes, 0);
  m.retainedByClass.assign(classes, 0);
  m.layerByClass.assign(classes, 0);
  for (double d : insertedDiameters)
    if (const int c = classOf(classEdges, d); c >= 0) ++m.insertedByClass[c];
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int c = classOf(classEdges, 2.0 * p.radius[i]);
    ++m.retainedParticles;
    m.retainedMass += p.mass[i];
    if (c >= 0) ++m.retainedByClass[c];
    if (!layer.contains(p.position[i])) continue;
    ++m.layerParticles;
    m.layerMass += p.mass[i];
    if (c >= 0) ++m.layerByClass[c];
  }
  m.fullLayerMass = density * layer.volume();
  m.massFraction = m.layerMass / m.fullLayerMass;
  m.retainedFractionByClass = fractions(m.retainedByClass, m.insertedByClass);
  m.layerFractionByClass = fractions(m.layerByClass, m.insertedByClass);
  return m;
}

void LayerMetrics::write(JsonObject& j) const {
  j.set("mass_fraction", massFraction);
  j.set("layer_mass", layerMass);
  j.set("full_layer_mass", fullLayerMass);
  j.set("layer_particles", layerParticles);
  j.set("particles_retained", retainedParticles);
  j.set("mass_retained", retainedMass);
  j.set("size_class_edges", classEdges);
  j.set("inserted_by_class", asDoubles(insertedByClass));
  j.set("retained_by_class", asDoubles(retainedByClass));
  j.set("layer_by_class", asDoubles(layerByClass));
  j.set("retained_fraction_by_class", retainedFractionByClass);
  j.set("layer_fraction_by_class", layerFractionByClass);
}

}  // namespace dpm
