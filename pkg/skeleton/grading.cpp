// SPDX-License-Identifier: MIT
#include "skeleton/grading.hpp"

#include <algorithm>

namespace capnmm {

Real sizeAtMassPassing(std::vector<Real> sizes, Real p) {
  if (sizes.empty()) return 0;
  std::sort(sizes.begin(), sizes.end());
  Real total = 0;
  for (Real d : sizes) total += d * d;
  Real below = 0, previousP = 0;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    const Real mass = sizes[k] * sizes[k];
    const Real pk = (below + 0.5 * mass) / total;
    if (p <= pk) {
      if (k == 0) return sizes[0];
      const Real t = (p - previousP) / (pk - previousP);
      return std::exp(std::log(sizes[k - 1]) + t * (std::log(sizes[k]) - std::log(sizes[k - 1])));
    }
    below += mass, previousP = pk;
  }
  return sizes.back();
}

}  // namespace capnmm
