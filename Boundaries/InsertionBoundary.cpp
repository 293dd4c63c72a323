#include "Boundaries/InsertionBoundary.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "Boundaries/RandomFill.h"

namespace dpm {

namespace {
void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("InsertionBoundary: " + what);
}
}  // namespace

InsertionBoundary::InsertionBoundary(const ParticleSizeDistribution& psd, const InsertionSettings& s)
    : psd_(psd), settings_(s) {
  require(s.lo.allFinite() && s.hi.allFinite() && (s.hi - s.lo).minCoeff() > 0.0, "the box needs finite hi > lo");
  require(std::isfinite(s.volumeRate) && s.volumeRate > 0.0, "the volume rate must be finite and > 0");
  require(std::isfinite(s.totalVolume) && s.totalVolume > 0.0, "the total volume must be finite and > 0");
  require(std::isfinite(s.interval) && s.interval > 0.0, "the interval must be finite and > 0");
  require(std::isfinite(s.start) && s.start >= 0.0, "the start time must be finite and >= 0");
  require(std::isfinite(s.density) && s.density > 0.0, "the density must be finite and > 0");
  require(s.velocity.allFinite(), "the velocity must be finite");
  require(s.totalVolume / (s.volumeRate * s.interval) <= 1e9,
          "the total volume needs more than 1e9 batches at this rate and interval");
}

std::size_t InsertionBoundary::batchCount() const {
  return std::size_t(std::ceil(settings_.totalVolume / (settings_.volumeRate * settings_.interval)));
}

std::size_t InsertionBoundary::insert(ParticleStore& p, const PeriodicBox& box, double time, std::mt19937_64& rng) {
  const std::size_t before = p.size();
  // batch k is due at start + k interval; its target is the volume the rate gives by then
  while (!done() && time >= settings_.start + double(batches_) * settings_.interval) {
    ++batches_;
    const double due = std::min(settings_.totalVolume, double(batches_) * settings_.volumeRate * settings_.interval);
    const std::size_t first = p.size();
    const FillResult r = RandomFill::fill(p, box, psd_, settings_.lo, settings_.hi, due - volume_, settings_.density,
                                          settings_.species, rng);
    for (std::size_t i = first; i < p.size(); ++i) p.velocity[i] = settings_.velocity;
    count_ += r.inserted;
    volume_ += r.volume;
    mass_ += r.mass;
  }
  return p.size() - before;
}

void InsertionBoundary::writeState(RestartWriter& w) const {
  w.put(std::uint64_t(batches_));
  w.put(std::uint64_t(count_));
  w.put(volume_);
  w.put(mass_);
}

void InsertionBoundary::readState(RestartReader& r) {
  batches_ = r.getUint();
  count_ = r.getUint();
  volume_ = r.getDouble();
  mass_ = r.getDouble();
}

}  // namespace dpm
