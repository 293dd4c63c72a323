#pragma once
// What the sliding and rolling springs of a pair do while it is inside the adhesion range without
// overlapping (only a law with a cohesion range has such pairs; they have no friction either way):
//   drop:   released, their energy booked as dissipated;
//   freeze: kept as they are, giving no force and not stretched, until the pair overlaps again
//           (they act again) or leaves the range (released then), as in MercuryDPM, which
//           produced the paper's results.
namespace dpm {

enum class AdhesionRangeSprings { drop, freeze };

}  // namespace dpm
