#include "Drivers/Spreading/MultiLayerParameters.h"

#include <sstream>

#include "Boundaries/ParticleSizeDistribution.h"

namespace dpm {

void MultiLayerParameters::addOptions(Options& o) {
  o.add("tool", tool, "the spreading tool: blade (--blade-thickness) or roller (--roller-radius)",
        {"blade", "roller"});
  o.add("layers", layers, "number of layers spread one on the other (the platform is lowered by --gap after each)",
        Range::between(1, 1000));
  o.add("dose-volume", doseVolume, "m^3", "solid volume of powder dosed in front of the tool for each layer after "
        "the first (mass = --density x volume); 0: the first heap's --powder-volume (the paper's heap)",
        Range::atLeast(0.0));
  o.add("return-speed", returnSpeed, "m/s", "top speed of the tool's return between layers (lifted, moved back "
        "above the bed, lowered; each leg from rest to rest, lifting and lowering at most g/2)", {0.0, 10.0, true, false});
  o.add("lift-height", liftHeight, "m", "how far above its next spreading height the tool moves back",
        {0.0, 0.1, true, false});
}

void MultiLayerParameters::finalise(const SpreadingParameters& scene) {
  if (doseVolume == 0.0) doseVolume = scene.powderVolume;
  const double meanVolume =
      ParticleSizeDistribution(scene.d10, scene.d50, scene.d90, scene.dMin, scene.dMax).meanVolume();
  const double particles = (scene.powderVolume + double(layers - 1) * doseVolume) / meanVolume;
  if (!(particles <= SpreadingParameters::maxParticles)) {
    std::ostringstream s;
    s.precision(3);
    s << "options --dose-volume, --layers: " << layers << " layers of " << doseVolume << " m^3 make about "
      << particles << " particles; allowed: at most " << SpreadingParameters::maxParticles;
    throw OptionError(s.str());
  }
}

}  // namespace dpm
