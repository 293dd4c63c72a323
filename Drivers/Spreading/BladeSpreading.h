#pragma once
// The paper's blade: a flat-bottomed blade at height --gap above the substrate pushes the heap
// along +x at --tool-speed until its front reaches the deletion plane.
#include "Drivers/Spreading/SpreadingSimulation.h"
#include "IO/Hdf5Writer.h"
#include "Walls/ConvexPolyhedronWall.h"

namespace dpm {

class BladeSpreading : public SpreadingSimulation {
 public:
  BladeSpreading() : SpreadingSimulation("BladeSpreading") {}

 protected:
  void addTool() override {
    height_ = 4.0 * scene_.gap + 10.0 * scene_.dMax + 2e-3;
    blade_ = &addWall<ConvexPolyhedronWall>(
        ConvexPolyhedronWall::blade(scene_.heapXMin, scene_.gap, scene_.bladeThickness, height_));
  }
  void startTool(double t) override {
    blade_->setTranslation(Vec3(scene_.toolSpeed, 0, 0), t, t + toolTravel() / scene_.toolSpeed);
  }
  double toolTravel() const override { return scene_.length - scene_.heapXMin; }
  std::string toolName() const override { return "blade"; }
  // The blade's cross-section in x-z now: x in [x_back, x_front], z in [z_bottom, z_top] (all y).
  void writeTool(Hdf5Writer& h5, const std::string& group) const override {
    const double front = scene_.heapXMin + blade_->displacement().x();
    h5.setAttribute(group, "shape", "blade");
    h5.setAttribute(group, "x_front", front);
    h5.setAttribute(group, "x_back", front - scene_.bladeThickness);
    h5.setAttribute(group, "z_bottom", scene_.gap);
    h5.setAttribute(group, "z_top", scene_.gap + height_);
    h5.setAttribute(group, "x_front_start", scene_.heapXMin);
  }

 private:
  ConvexPolyhedronWall* blade_ = nullptr;
  double height_ = 0.0;
};

}  // namespace dpm
