#pragma once
// The paper's blade: a flat-bottomed blade at height --gap above the substrate pushes the heap
// along +x at --tool-speed until its front reaches the deletion plane.
#include "Drivers/Spreading/SpreadingTool.h"
#include "IO/Hdf5Writer.h"
#include "Walls/ConvexPolyhedronWall.h"

namespace dpm {

class BladeTool : public SpreadingTool {
 public:
  void add(Simulation& sim, const SpreadingParameters& scene) override {
    scene_ = scene;
    height_ = 4.0 * scene_.gap + 10.0 * scene_.dMax + 2e-3;
    blade_ = &sim.addWall<ConvexPolyhedronWall>(
        ConvexPolyhedronWall::blade(scene_.heapXMin, scene_.gap, scene_.bladeThickness, height_));
  }
  void start(double t) override {
    blade_->setTranslation(Vec3(scene_.toolSpeed, 0, 0), t, t + travel() / scene_.toolSpeed);
  }
  double travel() const override { return scene_.length - scene_.heapXMin; }
  std::string name() const override { return "blade"; }
  // The blade's cross-section in x-z now: x in [x_back, x_front], z in [z_bottom, z_top] (all y).
  void write(Hdf5Writer& h5, const std::string& group) const override {
    const double front = scene_.heapXMin + blade_->displacement().x();
    const double bottom = scene_.gap + blade_->displacement().z();
    h5.setAttribute(group, "shape", "blade");
    h5.setAttribute(group, "x_front", front);
    h5.setAttribute(group, "x_back", front - scene_.bladeThickness);
    h5.setAttribute(group, "z_bottom", bottom);
    h5.setAttribute(group, "z_top", bottom + height_);
    h5.setAttribute(group, "x_front_start", scene_.heapXMin);
  }
  Wall& wall() override { return *blade_; }

 private:
  SpreadingParameters scene_;
  ConvexPolyhedronWall* blade_ = nullptr;
  double height_ = 0.0;
};

}  // namespace dpm
