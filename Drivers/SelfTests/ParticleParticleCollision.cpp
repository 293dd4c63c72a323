// Sphere 1 (--radius) hits sphere 2 (--radius2, at rest at the origin) at --speed, --angle degrees
// from the line of centres (z), with --spin about y (sphere 2: --spin2). Sphere 2 may be of another
// density and (--normal hertz) Young's modulus.
#include "Drivers/SelfTests/CollisionSimulation.h"
#include "Kernel/SpeciesOptions.h"

using namespace dpm;

class ParticleParticleCollision : public CollisionSimulation {
 public:
  ParticleParticleCollision() : CollisionSimulation("ParticleParticleCollision") { setTimeMax(2e-3); }

 protected:
  void addOptions(Options& o) override {
    species_.add(o);
    o.add("radius", radius_, "m", "radius of the moving sphere", Range::above(0.0));
    o.add("radius2", radius2_, "m", "radius of the sphere at rest; 0: same as --radius", Range::atLeast(0.0));
    o.add("speed", speed_, "m/s", "approach speed", Range::above(0.0));
    o.add("angle", angle_, "deg", "approach angle from the line of centres", {0.0, 90.0, false, true});
    o.add("spin", spin_, "rad/s", "angular velocity of the moving sphere about y", {});
    o.add("spin2", spin2_, "rad/s", "angular velocity of the sphere at rest about y", {});
    o.add("density2", density2_, "kg/m^3", "density of the sphere at rest; 0: --density", Range::atLeast(0.0));
    o.add("youngs-modulus2", modulus2_, "Pa", "Young's modulus of the sphere at rest (--normal hertz); 0: "
          "--youngs-modulus", Range::atLeast(0.0));
    o.add("gap", gap_, "-", "starting gap between the surfaces (beyond the adhesion range) over R_eff; it sets "
          "where within a time step the contact begins", Range::above(0.0));
  }

  void setupInitialConditions() override {
    const double r2 = radius2_ > 0.0 ? radius2_ : radius_;
    const double rho2 = density2_ > 0.0 ? density2_ : species_.density;
    const double m1 = sphereMass(radius_, species_.density), m2 = sphereMass(r2, rho2);
    const SpeciesParameters s = species_.make(m1 * m2 / (m1 + m2), normalModel());
    species().add(s);
    std::uint32_t species2 = 0;
    if (density2_ > 0.0 || modulus2_ > 0.0) {  // sphere 2 of its own material; the pair's constants are s's
      SpeciesParameters other = s;
      other.density = rho2;
      if (modulus2_ > 0.0) other.youngsModulus = modulus2_;
      species2 = std::uint32_t(species().add(other));
      species().set(0, species2, s);
    }
    setImpactSpeed(speed_);
    setGravity(Vec3::Zero());
    const double reff = radius_ * r2 / (radius_ + r2);
    const double range = s.usesAdhesion() ? s.adhesionForcePerRadius() * reff / s.adhesionStiffness : 0.0;
    const double a = angle_ * M_PI / 180.0;
    particles().add(Vec3::Zero(), Vec3::Zero(), r2, rho2, species2, Vec3(0, spin2_, 0));
    particles().add(Vec3(0, 0, radius_ + r2 + range + gap_ * reff), speed_ * Vec3(std::sin(a), 0, -std::cos(a)),
                    radius_, s.density, 0, Vec3(0, spin_, 0));
    // large spheres take longer than the default --time-max to cross their starting gap
    const double approach = (range + gap_ * reff) / (speed_ * std::cos(a));
    if (!options().given("time-max") && 2.0 * approach + 1e-3 > timeMax()) setTimeMax(2.0 * approach + 1e-3);
    startRecording(Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, 1, 0), range);
  }

  void observe(CollisionRecorder& recorder) const override {
    const ParticleStore& p = particles();
    const std::size_t mover = p.id[0] == 1 ? 0 : 1, target = 1 - mover;
    const double overlap = p.radius[0] + p.radius[1] - (p.position[mover] - p.position[target]).norm();
    recorder.observe(time(), overlap, p.velocity[mover] - p.velocity[target], p.angularVelocity[mover],
                     p.force[mover]);
  }

 private:
  SpeciesOptions species_;
  double radius_ = 18.5e-6, radius2_ = 0.0, speed_ = 0.1, angle_ = 0.0, spin_ = 0.0, spin2_ = 0.0;
  double density2_ = 0.0, modulus2_ = 0.0, gap_ = 0.01;
};

int main(int argc, char** argv) { return runDriver<ParticleParticleCollision>(argc, argv); }
