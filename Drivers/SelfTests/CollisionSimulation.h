#pragma once
// A verification driver that follows one collision: it shows the collision to a CollisionRecorder
// before the first step and after every step, ends the run once the pair is free again, and writes
// what the recorder measured into the summary.
#include <memory>

#include "Drivers/SelfTests/CollisionRecorder.h"
#include "Kernel/Simulation.h"

namespace dpm {

class CollisionSimulation : public Simulation {
 public:
  using Simulation::Simulation;

 protected:
  // The collision's frame and the adhesion range; called last in setupInitialConditions.
  void startRecording(const Vec3& normal, const Vec3& tangent, const Vec3& spinAxis, double range) {
    recorder_ = std::make_unique<CollisionRecorder>(normal, tangent, spinAxis, range);
    observe(*recorder_);  // the state before the first step: a contact may begin within it
  }
  // Gives the recorder the pair's overlap, relative velocity, the mover's spin and contact force now.
  virtual void observe(CollisionRecorder& recorder) const = 0;

  void actionsAfterTimeStep() override { observe(*recorder_); }
  bool continueSolve() override { return !recorder_ || !recorder_->finished(); }
  void actionsAfterSolve() override { recorder_->write(summary()); }

 private:
  std::unique_ptr<CollisionRecorder> recorder_;
};

}  // namespace dpm
