#include "audio/rasta_filter.h"

namespace vox::audio {

RastaFilter::State RastaFilter::MakeState() const {
  State s;
  s.past.assign(num_bands_, {0.0, 0.0, 0.0, 0.0});
  s.previous_output.assign(num_bands_, 0.0);
  return s;
}

void RastaFilter::Apply(double* log_bands, State* state) const {
  const bool started = state->frames_seen >= 4;
  for (int b = 0; b < num_bands_; ++b) {
    std::array<double, 4>& past = state->past[b];
    const double x = log_bands[b];
    double y = 0.0;
    if (started) {
      y = kNumerator[0] * x + kNumerator[1] * past[0] + kNumerator[2] * past[1] +
          kNumerator[3] * past[2] + kNumerator[4] * past[3] + kPole * state->previous_output[b];
    }
    state->previous_output[b] = y;
    past = {x, past[0], past[1], past[2]};
    log_bands[b] = y;
  }
  ++state->frames_seen;
}

}  // namespace vox::audio
