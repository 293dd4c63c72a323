#pragma once
// The force engine of one composed contact law: the law's loops (Kernel/ForceLoop.h) over the
// history arrays it owns.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "Kernel/ForceEngine.h"
#include "Kernel/ForceLoop.h"

namespace dpm {

template <class Law>
class ContactForceEngine final : public ForceEngine {
 public:
  using History = typename Law::History;
  ContactForceEngine(std::size_t walls, AdhesionRangeSprings rangeSprings,
                     DashpotVelocity dashpots = DashpotVelocity::halfStep)
      : rangeSprings_(rangeSprings), dashpots_(dashpots), wallContacts_(walls) {}

  std::string describe() const override { return Law::describe(); }
  bool keepsHistory() const override { return Law::hasHistory; }
  bool producesTorques() const override { return Law::torques; }
  std::string materialRefusal(const SpeciesParameters& s) const override { return Law::refusal(s); }

  double largestRange(const SpeciesTable& table, double largestRadius) const override {
    double range = 0.0;
    if constexpr (Law::hasRange)
      for (std::size_t a = 0; a < table.size(); ++a)
        for (std::size_t b = 0; b < table.size(); ++b)
          range = std::max(range, Law::range(table.pair(a, b), 0.5 * largestRadius));
    (void)table, (void)largestRadius;
    return range;
  }

  OscillatorProperties collision(const SpeciesParameters& mixed, const PairParameters& pair, double radiusI,
                                 double radiusJ, double speed) const override {
    return Law::NormalModel::collision(mixed, pair, radiusI, radiusJ, speed, dashpots_);
  }

  void addContactForces(ParticleStore& p, const NeighbourList& nl, const SpeciesTable& table, const PeriodicBox& box,
                        const Walls& walls, double dt, double largestRadius, Dissipation& dissipation,
                        ForceTally& tally, PairPassScratch& scratch, ThreadPool& pool) override {
    if constexpr (Law::hasHistory)
      if (pairHistory_.size() != nl.pairs()) throw std::logic_error("the pairs' history does not match the list");
    if (wallContacts_.size() < walls.size()) wallContacts_.resize(walls.size());  // walls added since
    if (dashpots_ == DashpotVelocity::predicted) {
      if (p.predictedVelocity.size() != p.size() || (Law::torques && p.predictedAngularVelocity.size() != p.size()))
        throw std::logic_error("predicted dashpots without the predicted velocities");
      addForces<DashpotVelocity::predicted>(p, nl, table, box, walls, dt, largestRadius, dissipation, tally, scratch,
                                            pool);
    } else {
      addForces<DashpotVelocity::halfStep>(p, nl, table, box, walls, dt, largestRadius, dissipation, tally, scratch,
                                           pool);
    }
  }

  double storedEnergy(const ParticleStore& p, const NeighbourList& nl, const SpeciesTable& table,
                      const PeriodicBox& box, const Walls& walls, double largestRadius) const override {
    return storedContactEnergy<Law>(p, nl, pairHistory_, table, box, walls, wallContacts_, largestRadius);
  }

  bool pairHasHistory(std::uint32_t k) const override {
    if constexpr (Law::hasHistory) return !pairHistory_[k].isZero();
    else return (void)k, false;
  }

  void carryPairHistory(NeighbourList& nl, ThreadPool* pool) override {
    if constexpr (Law::hasHistory) {
      std::vector<History> old;
      old.swap(pairHistory_);
      pairHistory_.assign(nl.pairs(), History());
      if (!old.empty() && nl.carriedFrom.size() == nl.pairs()) {
        auto take = [&](std::size_t first, std::size_t last, int) {
          for (std::size_t k = first; k < last; ++k) {
            const std::uint32_t from = nl.carriedFrom[k];
            if (from == NeighbourList::noHistory) continue;
            pairHistory_[k] = old[from & ~NeighbourList::swappedPartners];
            if (from & NeighbourList::swappedPartners) pairHistory_[k].swapPartners();
          }
        };
        if (pool) pool->parallelFor(nl.pairs(), 4096, take);
        else take(0, nl.pairs(), 0);
      }
    }
    nl.releaseCarriedFrom();
    (void)pool;
  }

  void remapWallContacts(const std::vector<std::uint32_t>& oldToNew) override {
    for (auto& wc : wallContacts_) wc.remap(oldToNew);
  }
  std::size_t wallContactCount() const override {
    std::size_t n = 0;
    for (const auto& wc : wallContacts_) n += wc.particle.size();
    return n;
  }
  double pairHistoryNorm(std::size_t k) const override {
    if constexpr (Law::hasHistory) {
      const double* x = reinterpret_cast<const double*>(&pairHistory_[k]);
      double s = 0.0;
      for (std::size_t c = 0; c < sizeof(History) / sizeof(double); ++c) s += x[c] * x[c];
      return std::sqrt(s);
    } else {
      return (void)k, 0.0;
    }
  }
  std::size_t memoryBytes() const override {
    std::size_t b = pairHistory_.capacity() * sizeof(History);
    for (const auto& wc : wallContacts_) b += wc.memoryBytes();
    return b;
  }

  void writeState(RestartWriter& w) const override {
    w.put(describe());
    w.putRecords(pairHistory_);
    w.put(std::uint64_t(wallContacts_.size()));
    for (const auto& wc : wallContacts_) {
      w.put(wc.particle);
      w.putRecords(wc.history);
    }
  }
  void readState(RestartReader& r) override {
    const std::string law = r.getString();
    if (law != describe())
      throw std::runtime_error("restart file '" + r.path() + "': written with the contact law (" + law +
                               "), this run has (" + describe() + ")");
    bool sizes = r.getRecords(pairHistory_);
    if (r.getUint() != wallContacts_.size())
      throw std::runtime_error("restart file '" + r.path() + "': the scene has another number of walls");
    for (auto& wc : wallContacts_) {
      r.get(wc.particle);
      sizes = r.getRecords(wc.history) && sizes;
    }
    if (!sizes) throw std::runtime_error("restart file '" + r.path() + "': its contact history has another layout");
  }

 // one per listed pair (for tests)
  std::vector<History>& pairHistory() { return pairHistory_; }

 private:
  template <DashpotVelocity Dashpots>
  void addForces(ParticleStore& p, const NeighbourList& nl, const SpeciesTable& table, const PeriodicBox& box,
                 const Walls& walls, double dt, double largestRadius, Dissipation& dissipation, ForceTally& tally,
                 PairPassScratch& scratch, ThreadPool& pool) {
    addPairForces<Law, Dashpots>(p, nl, pairHistory_, table, box, dt, rangeSprings_, dissipation, tally, scratch,
                                  pool);
    for (std::size_t w = 0; w < walls.size(); ++w)
      addWallForces<Law, Dashpots>(p, *walls[w], std::uint32_t(w), wallContacts_[w], table, dt, largestRadius,
                                   rangeSprings_, dissipation, tally, pool);
  }

  AdhesionRangeSprings rangeSprings_;
  DashpotVelocity dashpots_;
  std::vector<History> pairHistory_;  // one per listed pair (empty when the law keeps none)
  std::vector<WallContacts<History>> wallContacts_;  // one per wall
};

}  // namespace dpm
