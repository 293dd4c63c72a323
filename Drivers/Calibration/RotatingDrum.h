#pragma once
// The rotating drum (issue 15, docs/rotating-drum.md): the inside of a cylinder with its axis along
// y, periodic along the axis (a thin slice of a long drum: no end walls, whose friction would
// raise the angle), partly filled with the paper's powder, settled, then turned at one speed or
// at a list of speeds one after another. For each speed, after a start-up, the free surface is
// found at regular times (a contour of the coarse-grained volume fraction at half its bulk value,
// Analysis/Drum/DrumSurface.h) and a line is fitted to its middle part: the dynamic angle of repose
// is the mean of its angle to the horizontal, its fluctuation the standard deviation (as a
// GranuDrum reports). Optionally the drum then stops and the angle of the bed at rest is measured.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "Analysis/Drum/DrumSurface.h"
#include "Drivers/Spreading/PowderParameters.h"
#include "Kernel/Simulation.h"
#include "Walls/CylinderWall.h"

namespace dpm {

class RotatingDrum : public Simulation {
 public:
  enum class Phase { Settle, Startup, Measure, Stop, Done };
  RotatingDrum();

  // "a,b,c" -> {a, b, c}, each in (0, maxRpm]; OptionError naming --rpm-list otherwise.
  static std::vector<double> parseRpmList(const std::string& text);
  static constexpr double maxRpm = 1e4;
  // The solid volume the fill asks for is fill x drum volume x this (a random packing).
  static constexpr double nominalSolidFraction = 0.6;

 protected:
  void addOptions(Options& o) override;
  void setupInitialConditions() override;
  void actionsAfterTimeStep() override;
  bool continueSolve() override { return phase_ != Phase::Done; }
  void actionsAfterSolve() override;
  void writeState(RestartWriter& w) const override;
  void readState(RestartReader& r) override;
  std::string phase() const override;
  double expectedEndTime() const override;

 private:
  struct Sample {
    double time, angleDeg, bedRotation;
  };
  void fill();
  double rmsSpeed() const;
  double angularVelocity(std::size_t speed) const;  // rad/s of speed k
  double revolution(std::size_t speed) const { return 60.0 / rpms_[speed]; }
  // each phase lasts its revolutions, and at least its minimum time
  double startupDuration(std::size_t speed) const {
    return std::max(startupRevolutions_ * revolution(speed), startupTimeMin_);
  }
  double measureDuration(std::size_t speed) const {
    return std::max(measureRevolutions_ * revolution(speed), measureTimeMin_);
  }
  void startSpeed(std::size_t speed, double t);
  void startStop(double t);
  // The surface now; writes its series row (and, when `last`, the profile) into run.h5.
  DrumSurface measure(const std::string& label, bool last);
  double dynamicAngle(const DrumSurface& s) const;  // positive when the surface rises where the wall carries the bed
  double bedRotation() const;  // the bed's angular momentum / (its moment of inertia x drum speed)

  PowderParameters powder_;
  double drumRadius_ = 0.6e-3, drumWidth_ = 0.2e-3, fill_ = 0.4;
  double wallMuS_ = 1.0, wallMuR_ = 0.1;
  double rpm_ = 60.0;
  std::string rpmList_;
  double startupRevolutions_ = 0.25, measureRevolutions_ = 0.25;
  double startupTimeMin_ = 0.0, measureTimeMin_ = 0.0;
  int samples_ = 10;
  double settleSpeed_ = 5e-3, settleTimeMax_ = 0.08;
  bool stopAndSettle_ = false;
  double cgWidthRatio_ = 1.0, fitFraction_ = 0.6;
  double avalancheDrop_ = 5.0;  // deg

  std::vector<double> rpms_;
  CylinderWall* drum_ = nullptr;
  DrumSurfaceSettings surface_;
  double fallTime_ = 0.0, solidVolume_ = 0.0;
  std::size_t filled_ = 0;

  // state (in restart files)
  Phase phase_ = Phase::Settle;
  std::size_t speed_ = 0, sampleIndex_ = 0;
  double phaseStart_ = 0.0, settleEnd_ = -1.0, stopEnd_ = -1.0;
  double settledPhiBulk_ = 0.0, staticAngle_ = 0.0;
  bool staticValid_ = false;
  std::vector<std::vector<Sample>> samplesPerSpeed_;
};

}  // namespace dpm
