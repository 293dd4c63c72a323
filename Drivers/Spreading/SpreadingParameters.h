#pragma once
// The scene of the paper's spreading experiment (section 2.3, Tables 1 and 2) as options, with
// two presets: `small` (the default: the same physics on a narrower, shorter bed with less powder
// and a faster tool, a few minutes on 2 cores) and `paper` (the full scene, about 17200 particles).
#include <string>

#include "Drivers/Spreading/PowderParameters.h"

namespace dpm {

// The powder's options (material, friction, Bond number, sizes) are PowderParameters'.
struct SpreadingParameters : PowderParameters {
  std::string preset = "small";
  // the powder's friction against the tool and against the substrate (default: muS, muR)
  double toolMuS = 0.5, toolMuR = 0.1, substrateMuS = 0.5, substrateMuR = 0.1;
  // process
  double toolSpeed = 0.1, gap = 100e-6;
  double rollerRadius = 0.5e-3, bladeThickness = 0.3e-3;
  // scene: a bed periodic in y; particles past x = length are deleted
  double width = 0.25e-3, length = 4e-3;
  double powderVolume = 0.06e-9, heapXMin = 0.3e-3, heapXMax = 1.3e-3, insertionPacking = 0.3;
  // the layer whose mass fraction is MF: x in [layerXMin, layerXMax], z in [0, gap], all y
  double layerXMin = 1.3e-3, layerXMax = 3.5e-3;
  int sizeClasses = 10;
  // phases: settle until slow, spread, relax until static (each with a time cap)
  double settleSpeed = 5e-3, settleTimeMax = 0.05, staticSpeed = 2e-3, relaxTimeMax = 0.02;

  static constexpr double maxParticles = 1e8;  // about 60 GB
  void addOptions(Options& o);
  // Applies the preset to every option the user did not set; checks the options against each other.
  void finalise(const Options& o);
  // The powder's species, and its constants against the tool and the substrate: the same but for
  // the sliding and rolling friction coefficients (--tool-mu-s, ...; the powder's by default).
  SpeciesParameters toolSpecies() const { return speciesWithFriction(toolMuS, toolMuR); }
  SpeciesParameters substrateSpecies() const { return speciesWithFriction(substrateMuS, substrateMuR); }
};

}  // namespace dpm
