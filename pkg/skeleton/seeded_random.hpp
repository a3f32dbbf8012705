// SPDX-License-Identifier: MIT
// seeded_random.hpp: reproducible random numbers from a seed, the same on every platform.
#pragma once

#include <cstdint>
#include <random>

#include "core/math.hpp"

namespace capnmm {

/// std::mt19937_64 (its output is fixed by the standard) with hand-written draws: the standard
/// library's distributions differ between implementations, these do not.
class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1), 53 random bits.
  Real uniform() { return static_cast<Real>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform integer in [0, n), n > 0 (modulo bias below 2^-40 for n < 2^24).
  std::uint64_t index(std::uint64_t n) { return engine_() % n; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace capnmm
