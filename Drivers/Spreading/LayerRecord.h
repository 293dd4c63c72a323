#pragma once
// What one layer of a multi-layer bed is judged by, measured when that layer has come to rest.
// Layer k lies in z in [(k-1) gap, k gap] over the layer region x in [layer-x-min, layer-x-max]
// (heights from the build platform). Written to summary.json (one array per field under
// `layers`), to run.h5 (attributes of /layers/layer_k) and to restart files, all through visit().
namespace dpm {

struct LayerRecord {
  double layer = 0.0;       // k, from 1
  double completed = 0.0;   // 1: the layer came to rest; 0: --time-max ended the run first
  double zBottom = 0.0, zTop = 0.0;               // m, the layer's slab
  double dosedParticles = 0.0, dosedMass = 0.0;   // the powder dosed for this layer
  double doseBottom = 0.0;                         // m, bottom of its insertion box
  double returnTouchChecks = 0.0;  // phase checks at which a particle touched the tool on its way back before it
  double settleEndTime = 0.0, spreadEndTime = 0.0, relaxEndTime = 0.0;  // s
  double bedMass = 0.0;          // kg, particles with centres in the region's z in [0, zTop]
  double newMass = 0.0;          // kg, bedMass minus the bed's mass in [0, zBottom] after the layer below
  double massFraction = 0.0;     // MF_k = newMass / (rho V_layer); layer 1: the paper's MF
  double slabMassFraction = 0.0; // mass with centres in the slab / (rho V_layer)
  double doseRetainedFraction = 0.0;  // newMass / dosedMass
  double cv = 0.0, phiBarMean = 0.0, phiBarStd = 0.0;  // of phi_bar over the slab's depth
  double cvXY = 0.0, phiBarXYMean = 0.0;  // of the mass-conserving phi_bar_xy (particles centred in the slab)
  double solidFraction = 0.0;    // particle volume inside the slab (spheres cut exactly) / slab volume
  // the bed after this layer, z in [0, zTop]: MF (the mean of the layers' so far), cv, solid fraction
  double bedMassFraction = 0.0, bedCv = 0.0, bedSolidFraction = 0.0;
  double particlesOnPlate = 0.0, massOnPlate = 0.0;  // all particles left (not deleted)

  template <class Record, class F>
  static void visit(Record& r, F&& f) {
    f("layer", r.layer);
    f("completed", r.completed);
    f("z_bottom", r.zBottom);
    f("z_top", r.zTop);
    f("dosed_particles", r.dosedParticles);
    f("dosed_mass", r.dosedMass);
    f("dose_z_bottom", r.doseBottom);
    f("return_touch_checks", r.returnTouchChecks);
    f("settle_end_time", r.settleEndTime);
    f("spread_end_time", r.spreadEndTime);
    f("relax_end_time", r.relaxEndTime);
    f("bed_mass", r.bedMass);
    f("new_mass", r.newMass);
    f("mass_fraction", r.massFraction);
    f("slab_mass_fraction", r.slabMassFraction);
    f("dose_retained_fraction", r.doseRetainedFraction);
    f("cv", r.cv);
    f("phi_bar_mean", r.phiBarMean);
    f("phi_bar_std", r.phiBarStd);
    f("cv_xy", r.cvXY);
    f("phi_bar_xy_mean", r.phiBarXYMean);
    f("solid_fraction", r.solidFraction);
    f("bed_mass_fraction", r.bedMassFraction);
    f("bed_cv", r.bedCv);
    f("bed_solid_fraction", r.bedSolidFraction);
    f("particles_on_plate", r.particlesOnPlate);
    f("mass_on_plate", r.massOnPlate);
  }
};

}  // namespace dpm
