// SPDX-License-Identifier: MIT
// timing_stats.hpp: the order statistics the benchmarks quote (median, min, max of repeats).
#pragma once

#include <algorithm>
#include <vector>

namespace capnmm::bench {

/// TimingStats: median (upper median for an even count), min and max of a set of timings.
struct TimingStats {
  double median = 0, min = 0, max = 0;
};

/// The statistics of t (taken by value: t is sorted here, the caller's copy is not).
inline TimingStats timingStats(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return {t[t.size() / 2], t.front(), t.back()};
}

}  // namespace capnmm::bench
