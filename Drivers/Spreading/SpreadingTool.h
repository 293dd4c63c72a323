#pragma once
// The spreading tool (blade or roller) as an object a spreading driver holds: built behind the
// heap at rest, set in motion along +x at --tool-speed, stopped after its travel. Its translation
// starts from wherever the wall is when start() is called, so a driver may move it elsewhere
// first (the multi-layer driver raises it by one layer per spread).
#include <string>

#include "Drivers/Spreading/SpreadingParameters.h"
#include "Kernel/Simulation.h"

namespace dpm {

class Hdf5Writer;

class SpreadingTool {
 public:
  virtual ~SpreadingTool() = default;
  // Adds the tool's wall to `sim`, its front at heap-x-min, its bottom at the gap, at rest.
  virtual void add(Simulation& sim, const SpreadingParameters& scene) = 0;
  // Sets it moving along +x at the tool speed from time t for travel() / speed.
  virtual void start(double t) = 0;
  // Called once it has travelled travel() (its translation stops by itself).
  virtual void stop() {}
  // Distance it travels: it stops once it has swept the bed up to the deletion plane.
  virtual double travel() const = 0;
  virtual std::string name() const = 0;
  // Its shape and where it is now, as attributes of `group` in run.h5 (for figures).
  virtual void write(Hdf5Writer& h5, const std::string& group) const = 0;
  virtual Wall& wall() = 0;
};

}  // namespace dpm
