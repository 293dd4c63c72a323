// The README's example: a Ti-6Al-4V sphere dropped on the substrate; reports where it ends up.
#include "Kernel/Simulation.h"
#include "Walls/PlaneWall.h"

using namespace dpm;

class BouncingBall : public Simulation {
 public:
  BouncingBall() : Simulation("BouncingBall") { setTimeMax(0.05); }

 protected:
  void addOptions(Options& o) override { o.add("height", height_, "m", "drop height", Range::above(0.0)); }
  void setupInitialConditions() override {
    species().add(SpeciesParameters{});               // Table 1 of the paper
    addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero());  // the substrate z = 0
    particles().add(Vec3(0, 0, height_), Vec3::Zero(), 18.5e-6, 4430.0, 0);
  }
  void actionsAfterSolve() override { summary().set("final_height", particles().position[0].z()); }

 private:
  double height_ = 1e-3;
};

int main(int argc, char** argv) { return runDriver<BouncingBall>(argc, argv); }
