#pragma once
// The scene of the paper's spreading experiment (section 2.3, Tables 1 and 2) as options, with
// two presets: `small` (the default: the same physics on a narrower, shorter bed with less powder
// and a faster tool, a few minutes on 2 cores) and `paper` (the full scene, about 17200 particles).
#include <string>

#include "Base/PhysicalConstants.h"
#include "Kernel/Options.h"
#include "Species/SpeciesParameters.h"

namespace dpm {

struct SpreadingParameters {
  std::string preset = "small";
  // material (Table 1) and the study's factors (Table 2)
  double density = 4430.0, kn = 2.2, etaN = 3.3e-6, adhesionStiffnessRatio = 0.5;
  // --normal hertz: the material instead of k_n and eta_n (the run's normal model is set by the driver)
  std::string normalModel = "linear";
  double youngsModulus = 0.0, poissonRatio = 0.34, restitution = 0.0;
  double muS = 0.5, muR = 0.1, bondNumber = 0.0, surfaceEnergy = 0.0;
  // the powder's friction against the tool and against the substrate (default: muS, muR)
  double toolMuS = 0.5, toolMuR = 0.1, substrateMuS = 0.5, substrateMuR = 0.1;
  double d10 = 24e-6, d50 = 37e-6, d90 = 56e-6, dMin = 12e-6, dMax = 79e-6;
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
  // The powder (with --normal hertz: Hertz material, its restitution by default that of the linear
  // law's D50 pair, and the Bond number's cohesion as the simplified JKR with the same D50 pull-off).
  SpeciesParameters species() const;
  SpeciesParameters toolSpecies() const;
  SpeciesParameters substrateSpecies() const;
  // Bo_50 = 9 gamma / (4 rho D50^2 g)
  double surfaceEnergyFromBondNumber(double bo) const { return bo * 4.0 * density * d50 * d50 * standardGravity / 9.0; }
};

}  // namespace dpm
