// Deterministic annealing of the entropic prior weight Z (algorithms.md §1.10): in the
// free-energy reading F = E - T H(theta) the temperature is T = -Z, so starting at Z <= 0 (hot:
// maximum entropy / maximum likelihood) and raising Z to 1 (Brand's entropic prior, "maximum
// structure") lets EM settle the coarse structure before the prior starts extinguishing
// parameters. The schedule is linear in the iteration count; it was not recoverable from the
// sources, so every knob is exposed.
#pragma once

namespace vox::hmm {

struct ZSchedule {
  // Z at iteration 0. 0 = start as maximum likelihood (§1.10 suggests -1 or 0); a negative value
  // starts on the maximum-entropy side, which keeps all transitions alive early on.
  double z_start = 0.0;
  // Z after annealing. 1 = Brand's entropic prior (TR98-18 / NIPS 1998).
  double z_final = 1.0;
  // Iterations over which Z rises linearly from z_start to z_final; 20 is the low end of the
  // 20-50 recommended in §1.10, enough for k-means-initialised models. 0 = z_final throughout.
  int anneal_iterations = 20;

  // Z for EM iteration `iteration` (0-based): z_start + (z_final - z_start) * min(1, it / n).
  double At(int iteration) const;
  // True once Z has reached z_final (iteration >= anneal_iterations).
  bool Finished(int iteration) const { return iteration >= anneal_iterations; }
  // Throws vox::Error for non-finite values, z_start > z_final or a negative length.
  void Validate() const;
};

}  // namespace vox::hmm
