#include "Kernel/WallContacts.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace dpm {

void WallContacts::remap(const std::vector<std::uint32_t>& oldToNew) {
  constexpr std::uint32_t removed = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < particle.size(); ++k)
    if (oldToNew[particle[k]] != removed) order.push_back(k);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return oldToNew[particle[a]] < oldToNew[particle[b]]; });
  std::vector<std::uint32_t> p(order.size());
  std::vector<Vec3> s(sliding.empty() ? 0 : order.size()), r(rolling.empty() ? 0 : order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    p[k] = oldToNew[particle[order[k]]];
    if (!s.empty()) s[k] = sliding[order[k]];
    if (!r.empty()) r[k] = rolling[order[k]];
  }
  particle.swap(p);
  sliding.swap(s);
  rolling.swap(r);
}

}  // namespace dpm
