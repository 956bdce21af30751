#include "hmm/annealing.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace vox::hmm {

double ZSchedule::At(int iteration) const {
  if (anneal_iterations <= 0 || iteration >= anneal_iterations) return z_final;
  const double frac = std::clamp(static_cast<double>(iteration) / anneal_iterations, 0.0, 1.0);
  return z_start + (z_final - z_start) * frac;
}

void ZSchedule::Validate() const {
  if (!std::isfinite(z_start) || !std::isfinite(z_final))
    FailOption("Z schedule: z_start ({}) and z_final ({}) must be finite", z_start, z_final);
  if (z_start > z_final)
    FailOption("Z schedule: z_start ({}) must not exceed z_final ({}); annealing raises Z", z_start,
         z_final);
  if (anneal_iterations < 0)
    FailOption("Z schedule: anneal_iterations must be >= 0 (got {})", anneal_iterations);
}

}  // namespace vox::hmm
