#include "synth/pos_vel_states.h"

namespace vox::synth {

std::vector<PosVelGaussian> PosVelStates(const hmm::GaussianHmm& facial) {
  std::vector<PosVelGaussian> states;
  states.reserve(facial.outputs.size());
  for (const hmm::Gaussian& g : facial.outputs) states.push_back({g.mean, g.covariance});
  return states;
}

}  // namespace vox::synth
