#pragma once
// What one force pass (or one part of it) notes besides the forces: the largest overlap and the
// work done by the walls.
#include <cstdint>

namespace dpm {

struct ForceTally {
  double maxOverlapRatio = 0.0;  // largest overlap over the smaller diameter of its pair
  std::uint32_t maxOverlapI = 0, maxOverlapJ = 0;  // its slots (J: the wall's index when a wall)
  bool maxOverlapAtWall = false;
  double wallWork = 0.0;         // work done by the walls on the particles during the step

  // Keeps the larger maximum; of equal ones the lower slot, as the serial pass would.
  void merge(const ForceTally& other) {
    if (other.maxOverlapRatio > maxOverlapRatio ||
        (other.maxOverlapRatio == maxOverlapRatio && other.maxOverlapI < maxOverlapI)) {
      maxOverlapRatio = other.maxOverlapRatio;
      maxOverlapI = other.maxOverlapI;
      maxOverlapJ = other.maxOverlapJ;
      maxOverlapAtWall = other.maxOverlapAtWall;
    }
  }
};

}  // namespace dpm
