// The facial HMM's output Gaussians as the trajectory solver's [position, velocity] states:
// each state's output is a Gaussian over the 2K-vector [y_t, y_t - y_{t-1}] (TR-98-20 §2.2's
// "positions and velocities"), which is what eq. 3 weighs.
#pragma once

#include <vector>

#include "hmm/gaussian_hmm.h"
#include "synth/trajectory_solver.h"

namespace vox::synth {

std::vector<PosVelGaussian> PosVelStates(const hmm::GaussianHmm& facial);

}  // namespace vox::synth
