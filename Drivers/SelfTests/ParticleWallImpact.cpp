// One sphere hits the flat wall z = 0 at --speed, --angle degrees from the normal, with --spin
// about y (positive: rolls forward, +x, without slip when spin = speed/radius). With --normal hertz
// the wall has its own material (--wall-youngs-modulus, rigid by default; --wall-poisson-ratio).
#include <limits>

#include "Drivers/SelfTests/CollisionSimulation.h"
#include "Kernel/SpeciesOptions.h"
#include "Walls/PlaneWall.h"

using namespace dpm;

class ParticleWallImpact : public CollisionSimulation {
 public:
  ParticleWallImpact() : CollisionSimulation("ParticleWallImpact") { setTimeMax(2e-3); }

 protected:
  void addOptions(Options& o) override {
    species_.add(o);
    o.add("radius", radius_, "m", "particle radius", Range::above(0.0));
    o.add("speed", speed_, "m/s", "impact speed", Range::above(0.0));
    o.add("angle", angle_, "deg", "impact angle from the wall normal", {0.0, 90.0, false, true});
    o.add("spin", spin_, "rad/s", "angular velocity about y before impact", {});
    o.add("gravity", gravity_, "m/s^2", "gravity towards the wall", Range::atLeast(0.0));
    o.add("wall-youngs-modulus", wallModulus_, "Pa", "Young's modulus of the wall (--normal hertz); 0: rigid",
          Range::atLeast(0.0));
    o.add("wall-poisson-ratio", wallPoisson_, "-", "Poisson's ratio of the wall (--normal hertz); -1: the "
          "particle's", {-1.0, 0.5, false, true});
    o.add("gap", gap_, "-", "starting gap between the surface and the wall (beyond the adhesion range) over the "
          "radius; it sets where within a time step the contact begins", Range::above(0.0));
  }

  void setupInitialConditions() override {
    const SpeciesParameters s = species_.make(sphereMass(radius_, species_.density), normalModel());
    species().add(s);
    std::uint32_t wallSpecies = 0;
    if (normalModel() == "hertz") {  // the wall's own material; everything else as the particle's
      SpeciesParameters wall = s;
      wall.youngsModulus = wallModulus_ > 0.0 ? wallModulus_ : std::numeric_limits<double>::infinity();
      if (wallPoisson_ > -1.0) wall.poissonRatio = wallPoisson_;
      wallSpecies = std::uint32_t(species().add(wall));
      species().set(0, wallSpecies, s);
    }
    setImpactSpeed(speed_);
    setGravity(Vec3(0, 0, -gravity_));
    addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero()).species = wallSpecies;
    const double range = s.usesAdhesion() ? s.adhesionForcePerRadius() * radius_ / s.adhesionStiffness : 0.0;
    const double a = angle_ * M_PI / 180.0;
    particles().add(Vec3(0, 0, radius_ + range + gap_ * radius_), speed_ * Vec3(std::sin(a), 0, -std::cos(a)), radius_,
                    s.density, 0, Vec3(0, spin_, 0));
    // a large sphere takes longer than the default --time-max to cross its starting gap
    const double approach = (range + gap_ * radius_) / (speed_ * std::cos(a));
    if (!options().given("time-max") && 2.0 * approach + 1e-3 > timeMax()) setTimeMax(2.0 * approach + 1e-3);
    startRecording(Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, 1, 0), range);
  }

  void observe(CollisionRecorder& recorder) const override {
    const ParticleStore& p = particles();
    recorder.observe(time(), p.radius[0] - p.position[0].z(), p.velocity[0], p.angularVelocity[0],
                     p.force[0] - p.mass[0] * gravity());
  }

 private:
  SpeciesOptions species_;
  double radius_ = 18.5e-6, speed_ = 0.1, angle_ = 0.0, spin_ = 0.0, gravity_ = 0.0;
  double wallModulus_ = 0.0, wallPoisson_ = -1.0, gap_ = 0.01;
};

int main(int argc, char** argv) { return runDriver<ParticleWallImpact>(argc, argv); }
