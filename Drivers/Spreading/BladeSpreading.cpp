// The paper's blade: a flat-bottomed blade at height --gap above the substrate pushes the heap
// along +x at --tool-speed until its front reaches the deletion plane.
#include "Drivers/Spreading/SpreadingSimulation.h"
#include "Walls/ConvexPolyhedronWall.h"

using namespace dpm;

class BladeSpreading : public SpreadingSimulation {
 public:
  BladeSpreading() : SpreadingSimulation("BladeSpreading") {}

 protected:
  void addTool() override {
    const double height = 4.0 * scene_.gap + 10.0 * scene_.dMax + 2e-3;
    blade_ = &addWall<ConvexPolyhedronWall>(
        ConvexPolyhedronWall::blade(scene_.heapXMin, scene_.gap, scene_.bladeThickness, height));
  }
  void startTool(double t) override {
    blade_->setTranslation(Vec3(scene_.toolSpeed, 0, 0), t, t + toolTravel() / scene_.toolSpeed);
  }
  double toolTravel() const override { return scene_.length - scene_.heapXMin; }
  std::string toolName() const override { return "blade"; }

 private:
  ConvexPolyhedronWall* blade_ = nullptr;
};

int main(int argc, char** argv) { return runDriver<BladeSpreading>(argc, argv); }
