#pragma once
// The paper's counter-rotating roller: radius --roller-radius, its lowest point --gap above the
// substrate, moving along +x at --tool-speed and turning at -v_T / r about y, so that its lowest
// point moves forward at 2 v_T; it stops once its axis has reached the deletion plane.
#include "Drivers/Spreading/SpreadingTool.h"
#include "IO/Hdf5Writer.h"
#include "Walls/CylinderWall.h"

namespace dpm {

class RollerTool : public SpreadingTool {
 public:
  void add(Simulation& sim, const SpreadingParameters& scene) override {
    scene_ = scene;
    const double r = scene_.rollerRadius;
    roller_ = &sim.addWall<CylinderWall>(Vec3(scene_.heapXMin - r, 0, scene_.gap + r), Vec3(0, 1, 0), r, 0.0);
  }
  void start(double t) override {
    roller_->setAngularVelocity(-scene_.toolSpeed / scene_.rollerRadius);
    roller_->setTranslation(Vec3(scene_.toolSpeed, 0, 0), t, t + travel() / scene_.toolSpeed);
  }
  void stop() override { roller_->setAngularVelocity(0.0); }
  double travel() const override { return scene_.length - (scene_.heapXMin - scene_.rollerRadius); }
  std::string name() const override { return "roller"; }
  // The roller's cross-section in x-z now: a circle of `radius` about (axis_x, axis_z) (axis along y).
  void write(Hdf5Writer& h5, const std::string& group) const override {
    h5.setAttribute(group, "shape", "roller");
    h5.setAttribute(group, "axis_x", roller_->axisPoint().x());
    h5.setAttribute(group, "axis_z", roller_->axisPoint().z());
    h5.setAttribute(group, "radius", scene_.rollerRadius);
    h5.setAttribute(group, "axis_x_start", scene_.heapXMin - scene_.rollerRadius);
    h5.setAttribute(group, "angular_velocity_spreading", -scene_.toolSpeed / scene_.rollerRadius);
  }
  Wall& wall() override { return *roller_; }

 private:
  SpreadingParameters scene_;
  CylinderWall* roller_ = nullptr;
};

}  // namespace dpm
