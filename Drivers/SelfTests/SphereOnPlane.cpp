// A sphere resting on a plane inclined by --incline degrees (downhill is +x), launched along the
// plane with --speed and --spin about y (positive: rolls forward without slip at spin = speed/radius).
// Reports when it starts to roll without slip, and where and when it comes to rest.
#include "Kernel/SpeciesOptions.h"
#include "Kernel/Simulation.h"
#include "Walls/PlaneWall.h"

using namespace dpm;

class SphereOnPlane : public Simulation {
 public:
  SphereOnPlane() : Simulation("SphereOnPlane") { setTimeMax(0.05); }

 protected:
  void addOptions(Options& o) override {
    species_.add(o);
    o.add("radius", radius_, "m", "sphere radius", Range::above(0.0));
    o.add("speed", speed_, "m/s", "initial speed along the plane (+x)", {});
    o.add("spin", spin_, "rad/s", "initial angular velocity about y", {});
    o.add("incline", incline_, "deg", "inclination of the plane", {-89.0, 89.0, false, false});
    o.add("slip-tolerance", slipTolerance_, "-", "rolling without slip: |v - w R| below this fraction of the "
          "initial speed", Range::above(0.0));
    o.add("rest-tolerance", restTolerance_, "m/s", "at rest: speed below this", Range::above(0.0));
  }

  void setupInitialConditions() override {
    const SpeciesParameters s = species_.make(sphereMass(radius_, species_.density), normalModel());
    species().add(s);
    const double a = incline_ * M_PI / 180.0, g = standardGravity;
    setGravity(Vec3(g * std::sin(a), 0, -g * std::cos(a)));
    addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero());
    // start at the static overlap under the normal load (gravity plus adhesion)
    const double m = sphereMass(radius_, s.density);
    const double load = m * g * std::cos(a) + s.adhesionForcePerRadius() * radius_;
    particles().add(Vec3(0, 0, radius_ - load / s.normalStiffness), Vec3(speed_, 0, 0), radius_, s.density, 0,
                    Vec3(0, spin_, 0));
    slipLimit_ = slipTolerance_ * std::max(std::abs(speed_), std::abs(spin_) * radius_);
  }

  void actionsAfterTimeStep() override {
    const ParticleStore& p = particles();
    const double v = p.velocity[0].x(), w = p.angularVelocity[0].y();
    if (timeToRoll_ < 0.0 && std::abs(v - w * radius_) < slipLimit_) timeToRoll_ = time();
    if (timeToRest_ < 0.0 && p.velocity[0].norm() < restTolerance_ && std::abs(w) * radius_ < restTolerance_) {
      timeToRest_ = time();
      distanceToRest_ = p.position[0].x();
    }
  }
  bool continueSolve() override { return timeToRest_ < 0.0; }

  void actionsAfterSolve() override {
    const ParticleStore& p = particles();
    summary().set("final_speed", p.velocity[0].x());
    summary().set("final_spin", p.angularVelocity[0].y());
    summary().set("final_position", p.position[0].x());
    summary().set("time_to_roll", timeToRoll_ >= 0.0 ? timeToRoll_ : NAN);
    summary().set("time_to_rest", timeToRest_ >= 0.0 ? timeToRest_ : NAN);
    summary().set("distance_to_rest", timeToRest_ >= 0.0 ? distanceToRest_ : NAN);
  }

 private:
  SpeciesOptions species_;
  double radius_ = 18.5e-6, speed_ = 0.01, spin_ = 0.0, incline_ = 0.0;
  double slipTolerance_ = 1e-3, restTolerance_ = 1e-6, slipLimit_ = 0.0;
  double timeToRoll_ = -1.0, timeToRest_ = -1.0, distanceToRest_ = 0.0;
};

int main(int argc, char** argv) { return runDriver<SphereOnPlane>(argc, argv); }
