// The multi-layer bed's results: each layer when it has come to rest (run.h5 /layers/layer_k and a
// line on stdout), and at the end the whole bed and every layer in summary.json.
#include <cstdio>

#include "Analysis/Spreading/SlabSolidFraction.h"
#include "Drivers/Spreading/MultiLayerSpreading.h"
#include "IO/Hdf5Writer.h"

namespace dpm {

namespace {
std::string layerGroup(int k) { return "/layers/layer_" + std::to_string(k); }
}  // namespace

LayerRecord MultiLayerSpreading::measureLayer(int k, bool completed, LayerUniformity& map, LayerUniformity& bedMap) {
  const SpreadingParameters& s = scene_;
  const ParticleStore& p = particles();
  LayerRecord r = dose_;
  r.layer = double(k);
  r.completed = completed ? 1.0 : 0.0;
  r.zBottom = toolRaise(k);
  r.zTop = double(k) * s.gap;
  r.settleEndTime = spreadStartTime();
  r.spreadEndTime = spreadEndTime();
  r.relaxEndTime = relaxEndTime();
  // MF_k: the mass newly retained in the layer region up to this layer's top, over the mass of one
  // full layer volume. For layer 1 this is the paper's MF exactly (the same sums as LayerMetrics of
  // the single-spread drivers); the bed's MF is the mean of the layers'.
  const LayerVolume bed{s.layerXMin, s.layerXMax, s.width, r.zTop};
  const LayerVolume slab{s.layerXMin, s.layerXMax, s.width, s.gap, r.zBottom};
  const LayerVolume paperLayer{s.layerXMin, s.layerXMax, s.width, s.gap};
  const std::vector<double> edges = sizeDistribution().classEdges(s.sizeClasses);
  const LayerMetrics inBed = LayerMetrics::measure(p, bed, s.density, edges, insertedDiameters());
  const LayerMetrics inSlab = LayerMetrics::measure(p, slab, s.density, edges, insertedDiameters());
  const double below = records_.empty() ? 0.0 : records_.back().bedMass;
  r.bedMass = inBed.layerMass;
  r.newMass = inBed.layerMass - below;
  r.massFraction = r.newMass / (s.density * paperLayer.volume());
  r.slabMassFraction = inSlab.massFraction;
  r.doseRetainedFraction = r.dosedMass > 0.0 ? r.newMass / r.dosedMass : 0.0;
  map = LayerUniformity::measure(p, periodicBox(), slab, cg_);
  r.cv = map.statistics.cv;
  r.phiBarMean = map.statistics.mean;
  r.phiBarStd = map.statistics.std;
  r.cvXY = map.statisticsXY.cv;
  r.phiBarXYMean = map.statisticsXY.mean;
  r.solidFraction = SlabSolidFraction::measure(p, slab).solidFraction;
  bedMap = LayerUniformity::measure(p, periodicBox(), bed, cg_);
  r.bedMassFraction = inBed.layerMass / (s.density * paperLayer.volume() * double(k));
  r.bedCv = bedMap.statistics.cv;
  r.bedSolidFraction = SlabSolidFraction::measure(p, bed).solidFraction;
  r.particlesOnPlate = double(inBed.retainedParticles);
  r.massOnPlate = inBed.retainedMass;
  return r;
}

void MultiLayerSpreading::writeLayer(const LayerRecord& record, const LayerUniformity& map,
                                     const LayerUniformity& bedMap) {
  Hdf5Writer* h5 = output();
  if (!h5) return;
  const std::string group = layerGroup(int(record.layer));
  map.write(*h5, group);
  bedMap.write(*h5, group + "/bed");
  LayerRecord::visit(record, [&](const char* name, double v) { h5->setAttribute(group, name, v); });
  // the particles when the layer came to rest (the state a single spread ends in, for layer 1)
  const ParticleStore& p = particles();
  const hsize_t n = p.size();
  auto vectors = [&](const std::vector<Vec3>& v) {
    std::vector<double> flat;
    flat.reserve(3 * v.size());
    for (const Vec3& x : v) flat.insert(flat.end(), {x.x(), x.y(), x.z()});
    return flat;
  };
  h5->writeArray(group + "/particles/position", vectors(p.position), {n, 3});
  h5->writeArray(group + "/particles/velocity", vectors(p.velocity), {n, 3});
  h5->writeArray(group + "/particles/angular_velocity", vectors(p.angularVelocity), {n, 3});
  h5->writeArray(group + "/particles/radius", p.radius, {n});
  h5->writeArray(group + "/particles/id", std::vector<double>(p.id.begin(), p.id.end()), {n});
  h5->setAttribute(group, "time", time());
  tool().write(*h5, group + "/tool");
}

void MultiLayerSpreading::printLayer(const LayerRecord& r) const {
  std::printf("%s: layer %d of %d%s: MF = %.2f %% (new mass in z < %.3g m over x in [%.3g, %.3g] m), slab MF = %.2f %%, "
              "cv = %.3f, solid fraction %.3f; dose %.0f particles, %.1f %% of it retained in the layer region\n",
              driverName().c_str(), int(r.layer), options_.layers, r.completed > 0.0 ? "" : " (not at rest)",
              100.0 * r.massFraction, r.zTop, scene_.layerXMin, scene_.layerXMax, 100.0 * r.slabMassFraction, r.cv,
              r.solidFraction, r.dosedParticles, 100.0 * r.doseRetainedFraction);
}

void MultiLayerSpreading::actionsAfterSolve() {
  const SpreadingParameters& s = scene_;
  // a layer that --time-max cut short (dosed, not yet at rest) is measured as it is
  if (!returning_ && (records_.empty() || int(records_.back().layer) < layer_)) {
    LayerUniformity map, bedMap;
    records_.push_back(measureLayer(layer_, false, map, bedMap));
    writeLayer(records_.back(), map, bedMap);
    printLayer(records_.back());
  }
  const int layers = int(records_.size());
  int completed = 0;
  for (const LayerRecord& r : records_) completed += r.completed > 0.0 ? 1 : 0;
  JsonObject& j = summary();
  writeSceneSummary(j);
  j.set("layers_requested", options_.layers);
  j.set("layers_completed", completed);
  j.set("phases_completed", completed == options_.layers);
  j.set("dose_volume", options_.doseVolume);
  j.set("layer_mass_fraction_definition",
        "mass newly retained with centres in the layer region below the layer's top, over rho x layer volume "
        "(layer 1: the paper's MF)");
  std::vector<std::string> names;  // one array per field of LayerRecord, one value per layer
  std::vector<std::vector<double>> columns;
  for (const LayerRecord& r : records_) {
    std::size_t c = 0;
    LayerRecord::visit(r, [&](const char* name, double v) {
      if (columns.size() <= c) {
        names.push_back(name);
        columns.emplace_back();
      }
      columns[c++].push_back(v);
    });
  }
  JsonObject perLayer;
  for (std::size_t c = 0; c < columns.size(); ++c) perLayer.set(names[c], columns[c]);
  j.set("layers", perLayer);
  // the whole bed: z in [0, layers x gap] over the layer region
  const double top = double(layers) * s.gap;
  const LayerVolume bed{s.layerXMin, s.layerXMax, s.width, top};
  const LayerMetrics m = LayerMetrics::measure(particles(), bed, s.density, sizeDistribution().classEdges(s.sizeClasses),
                                               insertedDiameters());
  const LayerUniformity u = LayerUniformity::measure(particles(), periodicBox(), bed, cg_);
  const double solid = SlabSolidFraction::measure(particles(), bed).solidFraction;
  JsonObject b;
  b.set("z_top", top);
  b.set("mass", m.layerMass);
  b.set("particles", m.layerParticles);
  b.set("mass_fraction", m.massFraction);
  b.set("solid_fraction", solid);
  u.write(b);
  // the bed's profile at the end: each layer's slab as it is now (later passes fill earlier slabs)
  std::vector<double> slabMass, slabSolid;
  for (int k = 1; k <= layers; ++k) {
    const LayerVolume slab{s.layerXMin, s.layerXMax, s.width, s.gap, toolRaise(k)};
    slabMass.push_back(LayerMetrics::measure(particles(), slab, s.density, {}, {}).massFraction);
    slabSolid.push_back(SlabSolidFraction::measure(particles(), slab).solidFraction);
  }
  b.set("slab_mass_fraction", slabMass);
  b.set("slab_solid_fraction", slabSolid);
  b.set("particles_on_plate", m.retainedParticles);
  b.set("mass_on_plate", m.retainedMass);
  b.set("retained_fraction_by_class", m.retainedFractionByClass);
  b.set("size_class_edges", m.classEdges);
  j.set("bed", b);
  if (Hdf5Writer* h5 = output()) {
    u.write(*h5, "/bed");
    h5->setAttribute("/bed", "mass_fraction", m.massFraction);
    h5->setAttribute("/bed", "solid_fraction", solid);
    h5->setAttribute("/bed", "z_top", top);
    h5->setAttribute("/layers", "count", layers);
    h5->setAttribute("/tool", "name", tool().name());
    tool().write(*h5, "/tool");
    for (const LayerRecord& r : records_) addXdmfImage(u.xdmfImage(layerGroup(int(r.layer))));
    addXdmfImage(u.xdmfImage("/bed"));
  }
  std::printf("%s: bed of %d layers (z < %.3g m): MF = %.2f %%, cv = %.3f, solid fraction %.3f; %zu particles on the "
              "plate, %zu deleted\n",
              driverName().c_str(), layers, top, 100.0 * m.massFraction, u.statistics.cv, solid, m.retainedParticles,
              particlesDeleted());
}

}  // namespace dpm
