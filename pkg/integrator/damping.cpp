// SPDX-License-Identifier: MIT
#include "integrator/damping.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace capnmm {

void validate(const DampingParameters& d) {
  if (!std::isfinite(d.localDamping) || d.localDamping < 0 || d.localDamping >= 1)
    throw inputError("local_damping: Cundall's alpha must be in [0, 1) (got ", d.localDamping, ")");
  if (!std::isfinite(d.viscousDamping) || d.viscousDamping < 0)
    throw inputError("viscous_damping: c must be a finite number >= 0 (got ", d.viscousDamping,
                     " 1/s)");
}

}  // namespace capnmm
