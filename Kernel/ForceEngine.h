#pragma once
// The contact forces of a run, for the one contact law its options compose (chosen once, at the
// start): the engine owns the law's history of every pair and wall contact, carries it over when
// the neighbour list is rebuilt or the slots change, and books the dissipation by slot. The Kernel
// calls it a few times per step; no call is made per contact.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "Base/ParticleStore.h"
#include "Boundaries/PeriodicBox.h"
#include "IO/RestartFile.h"
#include "Kernel/EnergyBudget.h"
#include "Kernel/ForceTally.h"
#include "Kernel/NeighbourList.h"
#include "Kernel/ThreadPool.h"
#include "Species/ContactModels.h"
#include "Species/SpeciesTable.h"
#include "Walls/Wall.h"

namespace dpm {

struct PairPassScratch;

class ForceEngine {
 public:
  using Walls = std::vector<std::unique_ptr<Wall>>;
  virtual ~ForceEngine() = default;

  virtual std::string describe() const = 0;  // the model of each slot
  virtual bool keepsHistory() const = 0;
  virtual bool producesTorques() const = 0;  // tangential or rolling forces (else torques stay 0)
  // Why species s cannot be used with the law ("option --x: ..."), or "".
  virtual std::string materialRefusal(const SpeciesParameters& s) const = 0;
  // The largest separation beyond contact at which any pair of species interacts, for particles up
  // to `largestRadius` (0 without cohesion range).
  virtual double largestRange(const SpeciesTable& table, double largestRadius) const = 0;
  // Collision time, restitution and stable time step of a pair (radiusJ = 0: a wall) of these
  // constants at impact speed `speed` (the linear law's do not depend on it), with the run's dashpots.
  virtual OscillatorProperties collision(const SpeciesParameters& mixed, const PairParameters& pair, double radiusI,
                                         double radiusJ, double speed) const = 0;

  // The forces, torques and dissipation of all contacts of one step (pairs, then walls in order).
  virtual void addContactForces(ParticleStore& p, const NeighbourList& nl, const SpeciesTable& table,
                                const PeriodicBox& box, const Walls& walls, double dt, double largestRadius,
                                Dissipation& dissipation, ForceTally& tally, PairPassScratch& scratch,
                                ThreadPool& pool) = 0;
  // Energy stored in all contacts now.
  virtual double storedEnergy(const ParticleStore& p, const NeighbourList& nl, const SpeciesTable& table,
                              const PeriodicBox& box, const Walls& walls, double largestRadius) const = 0;

  // Whether old pair k carries history (asked by the neighbour list when slots changed).
  virtual bool pairHasHistory(std::uint32_t k) const = 0;
  // Takes the pairs' history over after a build of `nl` (see NeighbourList::carriedFrom).
  virtual void carryPairHistory(NeighbourList& nl, ThreadPool* pool) = 0;
  // Renumbers the wall contacts after the particle slots changed (oldToNew[old] == UINT32_MAX: removed).
  virtual void remapWallContacts(const std::vector<std::uint32_t>& oldToNew) = 0;
  virtual std::size_t wallContactCount() const = 0;
  // The size of pair k's history (the root of the sum of squares of its numbers), for tests.
  virtual double pairHistoryNorm(std::size_t k) const = 0;
  virtual std::size_t memoryBytes() const = 0;
  virtual void writeState(RestartWriter& w) const = 0;
  virtual void readState(RestartReader& r) = 0;
};

// The engine of the law `choice` composes, for a scene of `walls` walls, with dashpots that see
// `dashpots`; throws std::invalid_argument naming the option when the models are unknown or do
// not go together.
std::unique_ptr<ForceEngine> makeForceEngine(const ContactLawChoice& choice, std::size_t walls,
                                             DashpotVelocity dashpots = DashpotVelocity::halfStep);

}  // namespace dpm
